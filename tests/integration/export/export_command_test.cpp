// `clicker export` end to end: the files it lists, the true task it reads
// from the study folders, and no progress noise when stderr is not a terminal.
#include "csv_table.hpp"
#include "export_fixture.hpp"
#include "server_process.hpp"
#include "support/temp_dir.hpp"

#include <SQLiteCpp/Database.h>

#include <gtest/gtest.h>

#include <unistd.h>

namespace {

std::filesystem::path fresh_dir(const std::string& name)
{
    return clicker::testing::make_test_folder(std::filesystem::temp_directory_path() /
                                              ("clicker-export-cmd-" + std::to_string(::getpid()) + "-" + name));
}

// The fixture with its "nfs" study renamed to the shipped need-for-speed, so
// that the shipped study folder supplies the environment's true task.
std::filesystem::path need_for_speed_db(const std::filesystem::path& dir)
{
    const auto file = dir / "db.sqlite";
    clicker::testing::write_export_fixture(file);
    SQLite::Database db(file.string(), SQLite::OPEN_READWRITE);
    db.exec("UPDATE participants SET study = 'need-for-speed' WHERE study = 'nfs'; "
            "UPDATE external_ids SET study = 'need-for-speed' WHERE study = 'nfs'");
    return file;
}

} // namespace

TEST(ExportCommand, WritesEveryFileAndTheRawTables)
{
    const auto dir = fresh_dir("all");
    const auto db = need_for_speed_db(dir);
    const auto result = clicker::testing::run_clicker({"export", "--db", db.string(), "--out", (dir / "out").string(),
                                                       "--studies", std::string(CLICKER_SOURCE_DIR) + "/studies"});
    ASSERT_EQ(result.exit_code, 0) << result.output;
    for (const std::string name : {"steps.csv: 10 rows", "blocks.csv: 4 rows", "participants.csv: 3 rows",
                                   "responses.csv: 7 rows", "events.csv: 7 rows", "payments.csv: 2 rows",
                                   "tables/training_steps.csv: 10 rows"}) {
        EXPECT_NE(result.output.find(name), std::string::npos) << name << "\n" << result.output;
    }
    // Not a terminal: no progress lines.
    EXPECT_EQ(result.output.find('\r'), std::string::npos);
    // s-2 names no target_task: the shipped study's environment supplies its true task.
    const auto steps = clicker::testing::CsvTable::read(dir / "out" / "steps.csv");
    EXPECT_EQ(steps.at(6, "session_id"), "s-2");
    EXPECT_EQ(steps.at(6, "target_task"), "agentInRoom(agent0, room1)");
    EXPECT_EQ(steps.at(0, "target_task"), "blue"); // the block's own target_task wins
    std::filesystem::remove_all(dir);
}

TEST(ExportCommand, OneStudyAndNoStudyFolder)
{
    const auto dir = fresh_dir("one");
    const auto db = need_for_speed_db(dir);
    const auto result = clicker::testing::run_clicker({"export", "--db", db.string(), "--out", (dir / "out").string(),
                                                       "--study", "need-for-speed", "--studies",
                                                       (dir / "no-such-folder").string()});
    ASSERT_EQ(result.exit_code, 0) << result.output;
    EXPECT_NE(result.output.find("steps.csv: 8 rows"), std::string::npos) << result.output;
    const auto steps = clicker::testing::CsvTable::read(dir / "out" / "steps.csv");
    EXPECT_EQ(steps.at(6, "target_task"), "<NULL>");
    std::filesystem::remove_all(dir);
}

TEST(ExportCommand, RefusesWithoutItsArguments)
{
    EXPECT_EQ(clicker::testing::run_clicker({"export", "--db", "x.sqlite"}).exit_code, 2);
    const auto missing = clicker::testing::run_clicker({"export", "--db", "/nonexistent/db.sqlite", "--out",
                                                        (std::filesystem::temp_directory_path() / "clicker-x").string()});
    EXPECT_EQ(missing.exit_code, 1);
}
