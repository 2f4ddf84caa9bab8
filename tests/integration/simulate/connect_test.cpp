// `clicker simulate --connect`: five simulated participants of a one-block
// study run in real time against a real `clicker serve` (127.0.0.1, an
// ephemeral port, a real SQLite file) and complete; the server's database
// holds their participants, training sessions, steps and presses, and the
// summary's counts match those rows; signed in as a researcher, the run
// reports the server's own side from its health report. The options that make no sense against
// a server are refused.
#include "quick_study.hpp"
#include "support/query_int.hpp"
#include "server_process.hpp"

#include "server/auth/password_hash.hpp"
#include "server/auth/researcher_accounts.hpp"
#include "server/storage/database.hpp"

#include <SQLiteCpp/Database.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <future>
#include <memory>
#include <regex>
#include <thread>

using clicker::testing::quick_study;
using clicker::testing::quick_trainers;
using clicker::testing::run_clicker;
using clicker::testing::ServerProcess;
using clicker::testing::temp_dir;

namespace {

using clicker::testing::query_int;

// The number after `prefix` in the summary, or -1.
long long number_after(const std::string& output, const std::string& prefix)
{
    const std::regex pattern(prefix + R"((\d+))");
    std::smatch m;
    return std::regex_search(output, m, pattern) ? std::stoll(m[1].str()) : -1;
}

} // namespace

TEST(SimulateConnect, FiveParticipantsCompleteInRealTimeAgainstARunningServer)
{
    const auto dir = temp_dir("simulate-connect");
    const auto study = quick_study(dir);
    {
        // A researcher account: the run reads the server's health report with it.
        auto db = clicker::storage::open_database(dir / "server.sqlite", clicker::storage::Access::read_write);
        clicker::auth::add_researcher(*db, "loadtest", clicker::auth::hash_password("a long enough password"), 1);
    }
    ServerProcess server(dir / "server.sqlite", {"--study", study.string()});
    const std::string url = "ws://127.0.0.1:" + std::to_string(server.port());

    ::setenv("CLICKER_RESEARCHER_PASSWORD", "a long enough password", 1);
    const auto run = run_clicker({"simulate", "--study", study.string(), "--connect", url, "--participants", "5",
                                  "--rate", "5", "--seed", "7", "--trainers", quick_trainers(dir, 20).string(), "--quiet",
                                  "--researcher", "loadtest"});
    ::unsetenv("CLICKER_RESEARCHER_PASSWORD");
    ASSERT_EQ(run.exit_code, 0) << run.output;
    // The server's side, from its health report (signed in), over the run.
    EXPECT_GT(number_after(run.output, R"(server send lateness \(health report, due to sent\): )"), 0) << run.output;
    EXPECT_GT(number_after(run.output, "server: "), 0) << run.output; // write jobs
    EXPECT_NE(run.output.find("outcomes: completed=5\n"), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("failures: none"), std::string::npos) << run.output;
    EXPECT_NE(run.output.find(" 0 protocol errors"), std::string::npos) << run.output;
    EXPECT_EQ(number_after(run.output, R"(load: \d+ HTTP requests \([0-9.]+/s\), )"), 5) << run.output; // WebSockets
    const long long steps = number_after(run.output, "training: ");
    const long long presses = number_after(run.output, R"(training: \d+ steps, )");
    ASSERT_GT(steps, 0) << run.output;
    // Five blocks of at least a few steps each, and at most 20 (the patience) plus the finish delay's steps.
    EXPECT_GE(steps, 5 * 2);
    EXPECT_LE(steps, 5 * 30);
    EXPECT_EQ(server.stop(), 0);

    SQLite::Database db(server.db_file().string(), SQLite::OPEN_READONLY);
    // Ids carry the seed (S7) and the run (R<unix seconds>).
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM external_ids WHERE external_id LIKE 'SIMS7R%'"), 5);
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM participants WHERE status = 'completed'"), 5);
    EXPECT_EQ(query_int(db, "SELECT COUNT(DISTINCT cell) FROM participants"), 2); // balanced over both speeds
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM training_sessions WHERE stop_reason = 'finish_button'"), 5);
    EXPECT_EQ(query_int(db, "SELECT COUNT(DISTINCT session_id) FROM training_steps"), 5);
    // Every step the pages drew is a stored step (the page sees a step only after the server sent it).
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM training_steps"), steps);
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM training_renders"), steps);
    // A press sent after the block ended is not stored, so at most as many as were sent.
    const int stored = query_int(db, "SELECT COUNT(*) FROM training_feedback");
    EXPECT_GT(stored, 0);
    EXPECT_LE(stored, presses);
}

// A server killed mid-block (as a crash or `kill -9`) and started again on
// the same address: the page reconnects as the real page does, the server
// rebuilds the session from its committed rows, the presses the page had
// not seen acknowledged are sent again (and stored once), and the
// participant completes.
TEST(SimulateConnect, APageReconnectsAfterTheServerRestartsAndTheBlockCompletes)
{
    const auto dir = temp_dir("simulate-reconnect");
    const auto study = quick_study(dir);
    const auto db_file = dir / "server.sqlite";
    auto server = std::make_unique<ServerProcess>(db_file, std::vector<std::string>{"--study", study.string()});
    const std::string address = "127.0.0.1:" + std::to_string(server->port());

    auto simulation = std::async(std::launch::async, [&] {
        return run_clicker({"simulate", "--study", study.string(), "--connect", "ws://" + address, "--participants",
                            "1", "--seed", "3", "--trainers", quick_trainers(dir, 20).string(), "--quiet"});
    });
    // Wait until the block has a few committed steps, then kill the server.
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    int steps_before = 0;
    while (steps_before < 3 && std::chrono::steady_clock::now() < give_up) {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        try {
            SQLite::Database db(db_file.string(), SQLite::OPEN_READONLY);
            steps_before = query_int(db, "SELECT COUNT(*) FROM training_steps");
        } catch (const SQLite::Exception&) {
            // not created yet
        }
    }
    ASSERT_GE(steps_before, 3) << "the block did not start";
    server->kill_hard();
    server.reset();
    server = std::make_unique<ServerProcess>(db_file, std::vector<std::string>{"--study", study.string()}, address);

    const auto run = simulation.get();
    // The dropped socket is a failure the load generator reports (exit 1),
    // but the participant has no problem and completes.
    EXPECT_EQ(run.exit_code, 1) << run.output;
    EXPECT_NE(run.output.find("outcomes: completed=1\n"), std::string::npos) << run.output;
    EXPECT_EQ(run.output.find("problem:"), std::string::npos) << run.output;
    EXPECT_GE(number_after(run.output, R"(WebSockets \()"), 1) << run.output; // reconnection attempts
    EXPECT_GE(number_after(run.output, R"(load: \d+ HTTP requests \([0-9.]+/s\), )"), 2) << run.output;
    // Without --researcher the public /healthz says only that the server answers.
    EXPECT_NE(run.output.find("server: not read"), std::string::npos) << run.output;
    EXPECT_EQ(server->stop(), 0);

    SQLite::Database db(db_file.string(), SQLite::OPEN_READONLY);
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM participants WHERE status = 'completed'"), 1);
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM training_sessions WHERE stop_reason = 'finish_button'"), 1);
    EXPECT_GT(query_int(db, "SELECT COUNT(*) FROM training_steps"), steps_before);
    // Steps are numbered without a gap across the restart.
    EXPECT_EQ(query_int(db, "SELECT MAX(step_index) + 1 - COUNT(*) FROM training_steps"), 0);
    EXPECT_GT(query_int(db, "SELECT COUNT(*) FROM training_feedback"), 0);
}

TEST(SimulateConnect, RefusesOptionsThatBelongToTheServer)
{
    const auto db = run_clicker({"simulate", "--connect", "ws://127.0.0.1:9", "--db", "/tmp/never.sqlite"});
    EXPECT_EQ(db.exit_code, 2);
    EXPECT_NE(db.output.find("--db cannot be used with --connect"), std::string::npos) << db.output;
    const auto url = run_clicker({"simulate", "--connect", "http://127.0.0.1:9"});
    EXPECT_EQ(url.exit_code, 2);
    EXPECT_NE(url.output.find("expected ws://HOST:PORT"), std::string::npos) << url.output;
    const auto rate = run_clicker({"simulate", "--rate", "2"});
    EXPECT_EQ(rate.exit_code, 2);
    EXPECT_NE(rate.output.find("--rate needs --connect"), std::string::npos) << rate.output;
}

TEST(SimulateConnect, ANoServerAtTheAddressIsReportedNotWaitedFor)
{
    // A port bound but not listening: connecting is refused, and no other
    // test can take the port meanwhile.
    boost::asio::io_context ioc;
    boost::asio::ip::tcp::socket held(ioc);
    held.open(boost::asio::ip::tcp::v4());
    held.bind({boost::asio::ip::make_address("127.0.0.1"), 0});
    const auto port = held.local_endpoint().port();
    const auto run = run_clicker({"simulate", "--study", std::string(CLICKER_SOURCE_DIR) + "/tests/fixtures/one-block-study",
                                  "--connect", "ws://127.0.0.1:" + std::to_string(port), "--participants", "1", "--quiet"});
    EXPECT_EQ(run.exit_code, 1);
    EXPECT_NE(run.output.find("cannot reach clicker serve at 127.0.0.1:" + std::to_string(port)), std::string::npos)
        << run.output;
}
