// Finding 3: a short write failure must not strand a participant. A full
// disk (the test-only `--test-write-fault FILE`: every transaction fails
// while FILE exists), an external process holding SQLite's write lock, and a
// crash while writes fail: the block pauses ("saving") no more than a few
// steps ahead of what is stored, /healthz says degraded while rows wait, the
// block resumes when writes succeed again, and every participant completes
// with every step the page saw stored once, and every acknowledged press
// stored.
#include "fault_support.hpp"
#include "support/query_int.hpp"
#include "study_walk.hpp"

#include <SQLiteCpp/Database.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <fstream>
#include <future>
#include <regex>
#include <thread>

using namespace clicker::testing;
using namespace std::chrono_literals;
using nlohmann::json;

namespace {

// Stored steps so far, read beside the running server (WAL: readers never block its writer).
int stored_steps(const std::filesystem::path& db_file)
{
    try {
        SQLite::Database db(db_file.string(), SQLite::OPEN_READONLY);
        return query_int(db, "SELECT COUNT(*) FROM training_steps");
    } catch (const SQLite::Exception&) {
        return 0; // not created yet
    }
}

bool wait_until(const std::function<bool()>& condition, std::chrono::milliseconds limit)
{
    const auto give_up = std::chrono::steady_clock::now() + limit;
    while (std::chrono::steady_clock::now() < give_up) {
        if (condition()) {
            return true;
        }
        std::this_thread::sleep_for(50ms);
    }
    return condition();
}

// Whether the public /healthz answers 200 (ok) rather than 503 (degraded).
bool reports_ok(unsigned short port) { return http_get(port, "/healthz").result_int() == 200U; }

std::filesystem::path patient_trainers(const std::filesystem::path& dir)
{
    const auto file = dir / "trainers.json";
    std::ofstream(file) << R"({"page_seconds": [0.2, 0.4], "patience_steps": 30, "verification_pass": 1.0,
                              "screening_pass": 1.0})";
    return file;
}

long long number_after(const std::string& output, const std::string& prefix)
{
    const std::regex pattern(prefix + R"((\d+))");
    std::smatch m;
    return std::regex_search(output, m, pattern) ? std::stoll(m[1].str()) : -1;
}

// `clicker simulate --connect` against `address`, in the background.
std::future<CommandResult> simulate_against(const std::string& address, const std::filesystem::path& study,
                                            const std::filesystem::path& dir, int participants)
{
    return std::async(std::launch::async, [=] {
        return run_clicker({"simulate", "--study", study.string(), "--connect", "ws://" + address, "--participants",
                            std::to_string(participants), "--rate", "10", "--seed", "11", "--trainers",
                            patient_trainers(dir).string(), "--quiet"});
    });
}

// What must hold in the database after any fault: everyone completed, the
// steps of each block numbered without a gap and each stored once, every
// step the pages saw stored (no step ran ahead of storage and was then
// lost), and every press the server acknowledged stored.
void expect_nothing_lost(const std::filesystem::path& db_file, const CommandResult& run, int participants)
{
    SQLite::Database db(db_file.string(), SQLite::OPEN_READONLY);
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM participants WHERE status = 'completed'"), participants) << run.output;
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM (SELECT session_id FROM training_steps GROUP BY session_id "
                        "HAVING MAX(step_index) + 1 <> COUNT(*))"),
              0);
    const long long seen = number_after(run.output, "training: ");
    EXPECT_GT(seen, 0) << run.output;
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM training_steps"), seen) << run.output;
    const long long acknowledged = number_after(run.output, R"(suggestions, )");
    const int stored_inputs = query_int(db, "SELECT COUNT(*) FROM training_feedback") +
                              query_int(db, "SELECT COUNT(*) FROM training_suggestions") +
                              query_int(db, "SELECT COUNT(*) FROM training_inputs_after_end") +
                              query_int(db, "SELECT COUNT(*) FROM training_finish_requests"); // accepted or too early
    EXPECT_GE(acknowledged, 0) << run.output;
    EXPECT_GE(stored_inputs, acknowledged) << run.output;
}

} // namespace

TEST(StorageFaults, WhileTheDiskIsFullTheBlockPausesWithinTwoStepsAndResumesAfter)
{
    const auto dir = temp_dir("fault-disk");
    const auto fault = dir / "disk-full";
    ServerProcess server(dir / "db.sqlite",
                         {"--study", one_block_study_at(dir, 150).string(), "--test-write-fault", fault.string()});
    const std::string cookie = walk_to_training(server.port());
    boost::asio::io_context ioc;
    WsClient page(ioc, server.port(), cookie);
    ASSERT_FALSE(page.read_until_type("step", 20s).empty());
    ASSERT_TRUE(wait_until([&] { return stored_steps(server.db_file()) >= 2; }, 20s));

    std::ofstream(fault) << "full";
    // Steps the page is shown after the disk filled, until the block says it is saving.
    int steps_after_fault = 0;
    bool saving = false;
    while (!saving) {
        boost::beast::error_code ec;
        const std::string text = page.read(10s, ec);
        ASSERT_FALSE(ec) << "no pause within 10 s of the disk filling: " << ec.message();
        const auto m = json::parse(text);
        steps_after_fault += m["type"] == "step";
        saving = m["type"] == "paused" && m.value("reason", "") == "saving";
    }
    // The session never runs more than two steps ahead of what is stored (one may be in flight).
    EXPECT_LE(steps_after_fault, 3);
    EXPECT_TRUE(wait_until([&] { return !reports_ok(server.port()); }, 5s)) << "/healthz did not say degraded";
    // Held for longer than the first retries (a read that times out would
    // end the WebSocket, so the messages are read after the fault).
    std::this_thread::sleep_for(3s);
    EXPECT_FALSE(reports_ok(server.port()));

    std::filesystem::remove(fault);
    // Nothing was shown meanwhile: the next step comes after `resumed`.
    bool resumed = false;
    while (!resumed) {
        boost::beast::error_code ec;
        const std::string text = page.read(20s, ec);
        ASSERT_FALSE(ec) << "the block did not resume: " << ec.message();
        const auto m = json::parse(text);
        EXPECT_NE(m["type"], "step") << "a step while the block was saving: " << text;
        resumed = m["type"] == "resumed";
    }
    EXPECT_FALSE(page.read_until_type("step", 10s).empty());
    EXPECT_TRUE(wait_until([&] { return reports_ok(server.port()); }, 10s)) << "/healthz stayed degraded";
    page.stream().close(boost::beast::websocket::close_code::normal);
    EXPECT_EQ(server.stop(), 0);

    SQLite::Database db(server.db_file().string(), SQLite::OPEN_READONLY);
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM training_pauses WHERE reason = 'saving'"), 1);
    EXPECT_EQ(query_int(db, "SELECT MAX(step_index) + 1 - COUNT(*) FROM training_steps"), 0);
}

TEST(StorageFaults, ParticipantsTrainingThroughAFullDiskAllCompleteWithNothingLost)
{
    const auto dir = temp_dir("fault-disk-load");
    const auto study = one_block_study_at(dir, 150);
    const auto fault = dir / "disk-full";
    ServerProcess server(dir / "db.sqlite", {"--study", study.string(), "--test-write-fault", fault.string()});
    auto simulation = simulate_against("127.0.0.1:" + std::to_string(server.port()), study, dir, 4);
    ASSERT_TRUE(wait_until([&] { return stored_steps(server.db_file()) >= 5; }, 30s)) << "no block started";
    std::ofstream(fault) << "full";
    EXPECT_TRUE(wait_until([&] { return !reports_ok(server.port()); }, 5s));
    std::this_thread::sleep_for(4s);
    std::filesystem::remove(fault);
    const auto run = simulation.get();
    EXPECT_EQ(run.exit_code, 0) << run.output;
    EXPECT_TRUE(wait_until([&] { return reports_ok(server.port()); }, 10s));
    EXPECT_EQ(server.stop(), 0);
    expect_nothing_lost(server.db_file(), run, 4);
    SQLite::Database db(server.db_file().string(), SQLite::OPEN_READONLY);
    EXPECT_GE(query_int(db, "SELECT COUNT(*) FROM training_pauses WHERE reason = 'saving'"), 1);
}

TEST(StorageFaults, AnExternalWriteLockPausesTrainingUntilItIsReleased)
{
    const auto dir = temp_dir("fault-lock");
    const auto study = one_block_study_at(dir, 150);
    ServerProcess server(dir / "db.sqlite", {"--study", study.string()});
    auto simulation = simulate_against("127.0.0.1:" + std::to_string(server.port()), study, dir, 3);
    ASSERT_TRUE(wait_until([&] { return stored_steps(server.db_file()) >= 5; }, 30s)) << "no block started";
    {
        // Another process's long write transaction (a backup tool, a careless sqlite3 shell).
        // It waits its turn for the lock as such a tool would: the server's
        // writer commits many times a second, so a BEGIN without a busy
        // timeout fails now and then with "database is locked".
        SQLite::Database other(server.db_file().string(), SQLite::OPEN_READWRITE, 10'000);
        other.exec("BEGIN EXCLUSIVE");
        std::this_thread::sleep_for(8s);
        EXPECT_FALSE(reports_ok(server.port())) << "/healthz said ok while the lock held every write back";
        other.exec("COMMIT");
    }
    const auto run = simulation.get();
    EXPECT_EQ(run.exit_code, 0) << run.output;
    EXPECT_TRUE(wait_until([&] { return reports_ok(server.port()); }, 10s));
    EXPECT_EQ(server.stop(), 0);
    expect_nothing_lost(server.db_file(), run, 3);
}

TEST(StorageFaults, AServerKilledWhileWritesFailRebuildsEverySessionExactly)
{
    const auto dir = temp_dir("fault-disk-crash");
    const auto study = one_block_study_at(dir, 150);
    const auto fault = dir / "disk-full";
    const auto db_file = dir / "db.sqlite";
    const std::vector<std::string> args{"--study", study.string(), "--test-write-fault", fault.string()};
    auto server = std::make_unique<ServerProcess>(db_file, args);
    const std::string address = "127.0.0.1:" + std::to_string(server->port());
    auto simulation = simulate_against(address, study, dir, 3);
    ASSERT_TRUE(wait_until([&] { return stored_steps(db_file) >= 5; }, 30s)) << "no block started";
    std::ofstream(fault) << "full";
    EXPECT_TRUE(wait_until([&] { return !reports_ok(server->port()); }, 5s));
    std::this_thread::sleep_for(1500ms);
    server->kill_hard();
    server.reset();
    std::filesystem::remove(fault);
    server = std::make_unique<ServerProcess>(db_file, args, address);

    const auto run = simulation.get();
    // The dropped sockets are failures the load generator reports (exit 1); no participant has a problem.
    EXPECT_EQ(run.output.find("problem:"), std::string::npos) << run.output;
    EXPECT_EQ(server->stop(), 0);
    SQLite::Database db(db_file.string(), SQLite::OPEN_READONLY);
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM participants WHERE status = 'completed'"), 3) << run.output;
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM (SELECT session_id FROM training_steps GROUP BY session_id "
                        "HAVING MAX(step_index) + 1 <> COUNT(*))"),
              0);
    // No block failed to rebuild from its rows (that closes the page with 4002 and logs an error).
    EXPECT_EQ(server->output().tail().find("[error]"), std::string::npos) << server->output().tail();
}

// kill -9 twenty times in a row while two hundred participants train
// (`clicker simulate --connect`, the pages reconnecting and resending what
// was not acknowledged, as the real page does): every participant
// completes, no block fails to rebuild, and every acknowledged press is
// stored. Release only (the sanitizer preset leaves out TwoHundredParticipants).
TEST(StorageFaults, TwoHundredParticipantsSurviveTwentyKillsInARow)
{
    const auto dir = temp_dir("fault-kills");
    const auto study = one_block_study_at(dir, 150);
    const auto db_file = dir / "db.sqlite";
    // One load generator is one address: its 200 starts are not a flood.
    const std::vector<std::string> args{"--study", study.string(), "--starts-per-address", "1000"};
    auto server = std::make_unique<ServerProcess>(db_file, args);
    const std::string address = "127.0.0.1:" + std::to_string(server->port());
    auto simulation = std::async(std::launch::async, [&] {
        return run_clicker({"simulate", "--study", study.string(), "--connect", "ws://" + address, "--participants",
                            "200", "--rate", "25", "--seed", "13", "--trainers", patient_trainers(dir).string(),
                            "--quiet"});
    });
    ASSERT_TRUE(wait_until([&] { return stored_steps(db_file) >= 20; }, 30s)) << "no block started";
    std::string errors;
    for (int kill = 0; kill < 20; ++kill) {
        std::this_thread::sleep_for(600ms);
        server->kill_hard();
        const std::string tail = server->output().tail();
        if (tail.find("[error]") != std::string::npos) {
            errors += tail;
        }
        server.reset();
        server = std::make_unique<ServerProcess>(db_file, args, address);
    }
    const auto run = simulation.get();
    EXPECT_EQ(run.output.find("problem:"), std::string::npos) << run.output;
    EXPECT_EQ(server->stop(), 0);
    errors += server->output().tail().find("[error]") != std::string::npos ? server->output().tail() : "";
    EXPECT_EQ(errors, "") << "a block failed to rebuild after a kill";
    SQLite::Database db(db_file.string(), SQLite::OPEN_READONLY);
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM participants WHERE status = 'completed'"), 200) << run.output;
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM (SELECT session_id FROM training_steps GROUP BY session_id "
                        "HAVING MAX(step_index) + 1 <> COUNT(*))"),
              0);
    const long long acknowledged = number_after(run.output, R"(suggestions, )");
    const int stored_inputs = query_int(db, "SELECT COUNT(*) FROM training_feedback") +
                              query_int(db, "SELECT COUNT(*) FROM training_suggestions") +
                              query_int(db, "SELECT COUNT(*) FROM training_inputs_after_end") +
                              query_int(db, "SELECT COUNT(*) FROM training_finish_requests"); // accepted or too early
    EXPECT_GT(acknowledged, 0) << run.output;
    EXPECT_GE(stored_inputs, acknowledged) << run.output;
}

namespace {

// `chattr +i` / `-i` on each file: immutable even for root (CI runs as
// root, where file modes stop nothing). False where the file system or the
// capabilities do not allow it.
bool set_immutable(const std::vector<std::filesystem::path>& files, bool on)
{
    for (const auto& f : files) {
        const std::string command = std::string("chattr ") + (on ? "+i " : "-i ") + "'" + f.string() + "' 2>/dev/null";
        if (std::system(command.c_str()) != 0) {
            return false;
        }
    }
    return true;
}

} // namespace

// The database file and its WAL made read-only under a running block (an
// operator's mistake, a remount): as on a full disk, the block pauses, the
// server says degraded, and it resumes with nothing lost once the files
// are writable again.
TEST(StorageFaults, ADatabaseMadeReadOnlyMidBlockPausesItUntilWritableAgain)
{
    const auto dir = temp_dir("fault-readonly");
    const auto db_file = dir / "db.sqlite";
    ServerProcess server(db_file, {"--study", one_block_study_at(dir, 150).string()});
    const std::string cookie = walk_to_training(server.port());
    boost::asio::io_context ioc;
    WsClient page(ioc, server.port(), cookie);
    ASSERT_FALSE(page.read_until_type("step", 20s).empty());
    ASSERT_TRUE(wait_until([&] { return stored_steps(db_file) >= 2; }, 20s));
    const std::vector<std::filesystem::path> files{db_file, db_file.string() + "-wal"};
    if (!set_immutable(files, true)) {
        set_immutable(files, false);
        GTEST_SKIP() << "chattr +i is not allowed here (needs CAP_LINUX_IMMUTABLE on ext4 or similar)";
    }
    bool saving = false;
    int steps_after = 0;
    while (!saving) {
        boost::beast::error_code ec;
        const std::string text = page.read(10s, ec);
        if (ec) {
            set_immutable(files, false);
            FAIL() << "no pause within 10 s of the file becoming read-only: " << ec.message();
        }
        const auto m = json::parse(text);
        steps_after += m["type"] == "step";
        saving = m["type"] == "paused" && m.value("reason", "") == "saving";
    }
    EXPECT_LE(steps_after, 3);
    EXPECT_TRUE(wait_until([&] { return !reports_ok(server.port()); }, 5s));
    std::this_thread::sleep_for(2s);
    ASSERT_TRUE(set_immutable(files, false));
    bool resumed = false;
    while (!resumed) {
        boost::beast::error_code ec;
        const std::string text = page.read(20s, ec);
        ASSERT_FALSE(ec) << "the block did not resume: " << ec.message();
        const auto m = json::parse(text);
        EXPECT_NE(m["type"], "step") << text;
        resumed = m["type"] == "resumed";
    }
    EXPECT_FALSE(page.read_until_type("step", 10s).empty());
    EXPECT_TRUE(wait_until([&] { return reports_ok(server.port()); }, 10s));
    page.stream().close(boost::beast::websocket::close_code::normal);
    EXPECT_EQ(server.stop(), 0);
    SQLite::Database db(db_file.string(), SQLite::OPEN_READONLY);
    EXPECT_EQ(query_int(db, "SELECT MAX(step_index) + 1 - COUNT(*) FROM training_steps"), 0);
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM training_pauses WHERE reason = 'saving'"), 1);
}
