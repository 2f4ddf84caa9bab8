// `clicker backup` of a database `clicker serve` is writing under a
// `clicker simulate --connect` load: the copy restores, serves (a new
// participant starts on it) and exports every step committed before the
// backup began.
#include "csv_table.hpp"
#include "quick_study.hpp"
#include "server_process.hpp"

#include <SQLiteCpp/Database.h>
#include <SQLiteCpp/Statement.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <fstream>
#include <future>
#include <set>
#include <thread>

using clicker::testing::run_clicker;
using clicker::testing::ServerProcess;
using clicker::testing::temp_dir;

namespace {

using StepKey = std::pair<std::string, long long>;

std::set<StepKey> committed_step_keys(const std::filesystem::path& db_file)
{
    SQLite::Database db(db_file.string(), SQLite::OPEN_READONLY);
    SQLite::Statement rows(db, "SELECT session_id, step_index FROM training_steps");
    std::set<StepKey> out;
    while (rows.executeStep()) {
        out.insert({rows.getColumn(0).getString(), rows.getColumn(1).getInt64()});
    }
    return out;
}

} // namespace

TEST(Backup, ACopyTakenUnderLoadRestoresServesAndExportsWhatWasCommittedBeforeIt)
{
    const auto dir = temp_dir("backup-load");
    const auto study = clicker::testing::quick_study(dir);
    const auto live = dir / "live" / "clicker.sqlite";
    auto server = std::make_unique<ServerProcess>(live, std::vector<std::string>{"--study", study.string()});
    auto load = std::async(std::launch::async, [&] {
        return run_clicker({"simulate", "--study", study.string(), "--connect",
                            "ws://127.0.0.1:" + std::to_string(server->port()), "--participants", "4", "--rate", "4",
                            "--seed", "5", "--trainers", clicker::testing::quick_trainers(dir, 30).string(), "--quiet"});
    });
    // Wait until blocks are running, then back up in the middle of them.
    std::set<StepKey> before;
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (before.size() < 12 && std::chrono::steady_clock::now() < give_up) {
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
        try {
            before = committed_step_keys(live);
        } catch (const SQLite::Exception&) {
            // the tables are not there yet
        }
    }
    ASSERT_GE(before.size(), 12U) << "the simulated participants did not start training";
    const auto backup =
        run_clicker({"backup", "--db", live.string(), "--out", (dir / "backups" / "copy.sqlite").string()});
    ASSERT_EQ(backup.exit_code, 0) << backup.output;
    EXPECT_NE(backup.output.find("integrity_check: ok"), std::string::npos) << backup.output;
    EXPECT_NE(backup.output.find("study need-for-speed: "), std::string::npos) << backup.output;
    EXPECT_NE(backup.output.find(" training_steps "), std::string::npos) << backup.output;

    const auto run = load.get();
    EXPECT_EQ(run.exit_code, 0) << run.output; // the load went on undisturbed
    ASSERT_EQ(server->stop(), 0);
    server.reset();
    const auto after = committed_step_keys(live);
    const auto in_copy = committed_step_keys(dir / "backups" / "copy.sqlite");
    EXPECT_GT(after.size(), before.size()); // the backup was taken mid-run
    for (const auto& step : before) {
        EXPECT_TRUE(in_copy.count(step)) << step.first << " step " << step.second;
    }
    EXPECT_LE(in_copy.size(), after.size());

    // Restore as docs/OPERATIONS.md says: the copy in place of the database.
    const auto restored = dir / "restored" / "clicker.sqlite";
    std::filesystem::create_directories(restored.parent_path());
    std::filesystem::copy_file(dir / "backups" / "copy.sqlite", restored);
    {
        ServerProcess again(restored, {"--study", study.string()});
        const auto health = clicker::testing::http_get(again.port(), "/healthz");
        EXPECT_EQ(health.result_int(), 200) << health.body();
        EXPECT_EQ(nlohmann::json::parse(health.body())["status"], "ok");
        const auto start =
            clicker::testing::http_send(again.port(), boost::beast::http::verb::post, "/api/participants",
                                        R"({"query": "PROLIFIC_PID=after-restore&STUDY_ID=s&SESSION_ID=x"})");
        EXPECT_EQ(start.result_int(), 200) << start.body();
        EXPECT_EQ(again.stop(), 0);
    }
    const auto exported = run_clicker({"export", "--db", restored.string(), "--out", (dir / "csv").string()});
    ASSERT_EQ(exported.exit_code, 0) << exported.output;
    const auto steps = clicker::testing::CsvTable::read(dir / "csv" / "steps.csv");
    std::set<StepKey> exported_steps;
    for (std::size_t r = 0; r < steps.rows.size(); ++r) {
        exported_steps.insert({steps.at(r, "session_id"), std::stoll(steps.at(r, "step_index"))});
    }
    for (const auto& step : before) {
        EXPECT_TRUE(exported_steps.count(step)) << step.first << " step " << step.second;
    }
    SQLite::Database db(restored.string(), SQLite::OPEN_READONLY);
    EXPECT_EQ(db.execAndGet("SELECT COUNT(*) FROM external_ids WHERE external_id = 'after-restore'").getInt(), 1);
}

TEST(Backup, IntoAFolderKeepsTheNewestN)
{
    const auto dir = temp_dir("backup-keep");
    const auto live = dir / "study.sqlite";
    ASSERT_EQ(run_clicker({"backup", "--db", live.string(), "--out", (dir / "b/").string()}).exit_code,
              1); // no database yet
    {
        ServerProcess server(live, {"--study", std::string(CLICKER_SOURCE_DIR) + "/tests/fixtures/one-block-study"});
    }
    // Older backups of this database, and a file that is not one of them.
    std::filesystem::create_directories(dir / "b");
    for (const char* name : {"study-20240101T000000Z.sqlite", "study-20240102T000000Z.sqlite", "notes.sqlite"}) {
        std::filesystem::copy_file(live, dir / "b" / name);
    }
    const auto run = run_clicker({"backup", "--db", live.string(), "--out", (dir / "b/").string(), "--keep", "2"});
    ASSERT_EQ(run.exit_code, 0) << run.output;
    EXPECT_NE(run.output.find("removed the older backup " + (dir / "b" / "study-20240101T000000Z.sqlite").string()),
              std::string::npos)
        << run.output;
    EXPECT_FALSE(std::filesystem::exists(dir / "b" / "study-20240101T000000Z.sqlite"));
    EXPECT_TRUE(std::filesystem::exists(dir / "b" / "study-20240102T000000Z.sqlite"));
    EXPECT_TRUE(std::filesystem::exists(dir / "b" / "notes.sqlite"));
    std::size_t backups = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir / "b")) {
        backups += e.path().filename().string().rfind("study-", 0) == 0 ? 1 : 0;
    }
    EXPECT_EQ(backups, 2U);
    EXPECT_EQ(
        run_clicker({"backup", "--db", live.string(), "--out", (dir / "x.sqlite").string(), "--keep", "2"}).exit_code,
        2);
}
