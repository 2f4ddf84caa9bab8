// `clicker serve` refuses, in one line, to start where it could not keep its
// promises: on a database another server already serves, or one it cannot
// write (before, it said "ok" and the first participant got "could not
// save"); and `clicker admin add-user` run as root leaves the database
// writable for the service user.
#include "server_process.hpp"

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

using clicker::testing::run_clicker;
using clicker::testing::run_program;
using clicker::testing::ServerProcess;
using clicker::testing::temp_dir;

namespace {

const std::string study = std::string(CLICKER_SOURCE_DIR) + "/tests/fixtures/one-block-study";

// The service user of these tests when they run as root (as CI's container
// does): nobody, through util-linux's setpriv.
constexpr uid_t service_uid = 65534;
const std::vector<std::string> as_service_user{"/usr/bin/setpriv", "--reuid=65534", "--regid=65534", "--clear-groups"};

bool can_switch_user() { return ::geteuid() == 0 && ::access(as_service_user[0].c_str(), X_OK) == 0; }

std::vector<std::string> serve_args(const std::filesystem::path& db)
{
    return {clicker::testing::clicker_binary(), "serve", "--listen", "127.0.0.1:0", "--study", study, "--db", db.string()};
}

// The lines a command printed that are not empty.
std::size_t lines(const std::string& text)
{
    std::size_t n = 0;
    for (std::size_t at = 0; at < text.size();) {
        const auto end = text.find('\n', at);
        n += end != at ? 1 : 0;
        at = end == std::string::npos ? text.size() : end + 1;
    }
    return n;
}

} // namespace

TEST(ServeRefuses, ADatabaseAnotherServerAlreadyServes)
{
    const auto dir = temp_dir("serve-twice");
    ServerProcess first(dir / "study.sqlite", {"--study", study});
    const auto second =
        run_clicker({"serve", "--listen", "127.0.0.1:0", "--study", study, "--db", (dir / "study.sqlite").string()});
    EXPECT_EQ(second.exit_code, 1) << second.output;
    EXPECT_EQ(lines(second.output), 1U) << second.output;
    EXPECT_NE(second.output.find("clicker serve: another clicker already serves " + (dir / "study.sqlite").string()),
              std::string::npos)
        << second.output;
    EXPECT_EQ(second.output.find("listening"), std::string::npos);
    // The first server is untouched; once it stopped, the file may be served again.
    EXPECT_EQ(clicker::testing::http_get(first.port(), "/healthz").result_int(), 200);
    EXPECT_EQ(first.stop(), 0);
    ServerProcess third(dir / "study.sqlite", {"--study", study});
    EXPECT_EQ(clicker::testing::http_get(third.port(), "/healthz").result_int(), 200);
}

TEST(ServeRefuses, AFolderItCannotWrite)
{
    const auto dir = temp_dir("serve-readonly");
    const auto folder = dir / "data";
    std::filesystem::create_directories(folder);
    std::vector<std::string> argv = serve_args(folder / "study.sqlite");
    if (can_switch_user()) {
        argv.insert(argv.begin(), as_service_user.begin(), as_service_user.end()); // root's folder, 0755
    } else if (::geteuid() != 0) {
        std::filesystem::permissions(folder, std::filesystem::perms::owner_read | std::filesystem::perms::owner_exec);
    } else {
        GTEST_SKIP() << "root without setpriv can write anywhere";
    }
    const auto run = run_program(argv);
    std::filesystem::permissions(folder, std::filesystem::perms::owner_all);
    EXPECT_EQ(run.exit_code, 1) << run.output;
    EXPECT_EQ(lines(run.output), 1U) << run.output;
    EXPECT_NE(run.output.find("clicker serve: cannot serve " + (folder / "study.sqlite").string() + ": the folder " +
                              folder.string() + " is not writable by this process"),
              std::string::npos)
        << run.output;
    EXPECT_FALSE(std::filesystem::exists(folder / "study.sqlite"));
}

// The finding of issue 14: `sudo clicker admin add-user` on the service's
// database made the files root's; the service then could not save anything.
TEST(AdminAsRoot, LeavesTheDatabaseToTheServiceUser)
{
    if (!can_switch_user()) {
        GTEST_SKIP() << "needs root and setpriv";
    }
    const auto dir = temp_dir("admin-root");
    const auto state = dir / "var-lib-clicker";
    std::filesystem::create_directories(state);
    ASSERT_EQ(::chown(state.c_str(), service_uid, service_uid), 0);
    const auto db = state / "study" / "clicker.sqlite";
    const auto added =
        run_program({clicker::testing::clicker_binary(), "admin", "add-user", "alice", "--db", db.string()}, "a long enough password\n");
    ASSERT_EQ(added.exit_code, 0) << added.output;
    for (const auto& path : {db, db.parent_path()}) {
        struct stat st {};
        ASSERT_EQ(::stat(path.c_str(), &st), 0);
        EXPECT_EQ(st.st_uid, service_uid) << path;
    }
    // The service user serves it and can store a participant.
    ServerProcess server(db, clicker::testing::ServerOptions{{"--study", study}, "127.0.0.1:0", std::nullopt, as_service_user});
    const auto start = clicker::testing::http_send(server.port(), boost::beast::http::verb::post, "/api/participants",
                                                   R"({"query": "PROLIFIC_PID=p1&STUDY_ID=s&SESSION_ID=x"})");
    EXPECT_EQ(start.result_int(), 200) << start.body();
    EXPECT_EQ(server.stop(), 0);
    // A file root kept (as before the fix) is refused at start, in one line.
    ASSERT_EQ(::chown(db.c_str(), 0, 0), 0);
    const auto refused = run_program([&] {
        auto argv = serve_args(db);
        argv.insert(argv.begin(), as_service_user.begin(), as_service_user.end());
        return argv;
    }());
    EXPECT_EQ(refused.exit_code, 1) << refused.output;
    EXPECT_NE(refused.output.find("the database file " + db.string() +
                                  " is not writable by this process (user nobody; the file belongs to root)"),
              std::string::npos)
        << refused.output;
}

// A prefix goes into every URL and the cookie's Path: one with an empty, "."
// or ".." segment would name another place than the one the browser asks.
TEST(ServeRefuses, APathPrefixThatIsNotAPlainPath)
{
    const auto dir = temp_dir("serve-prefix");
    for (const std::string prefix : {"/s/../x/", "/s/./x", "/s//x", "/..", "s/x", "/s/x?y"}) {
        const auto out = run_clicker({"serve", "--listen", "127.0.0.1:0", "--study", study, "--db",
                                      (dir / "study.sqlite").string(), "--path-prefix", prefix});
        EXPECT_EQ(out.exit_code, 2) << prefix << ": " << out.output;
        EXPECT_NE(out.output.find("--path-prefix must be a path"), std::string::npos) << prefix << ": " << out.output;
    }
}
