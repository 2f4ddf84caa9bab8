// clicker backup's copy: consistent while the writer commits, checked, one
// self-contained file, never over an existing file; and what it describes.
#include "server/storage/backup.hpp"
#include "server/storage/database.hpp"
#include "server/storage/database_contents.hpp"
#include "server/storage/migrations.hpp"
#include "server/storage/writer.hpp"

#include "support/temp_dir.hpp"

#include <SQLiteCpp/Database.h>
#include <gtest/gtest.h>

#include <atomic>
#include <fstream>
#include <thread>

using namespace clicker::storage;

namespace {

WriteJob insert_session(int i)
{
    return WriteJob{[i](SQLite::Database& db) {
                        db.exec("INSERT INTO sessions VALUES ('s" + std::to_string(i) + "', 's', 'e', 1, 1, 1000, 0)");
                    },
                    {},
                    false};
}

int rows_in(const std::filesystem::path& file, const std::string& table)
{
    SQLite::Database db(file.string(), SQLite::OPEN_READONLY);
    return db.execAndGet("SELECT COUNT(*) FROM " + table).getInt();
}

} // namespace

TEST(Backup, CopiesOneCommittedStateWhileTheWriterKeepsCommitting)
{
    const auto dir = clicker::testing::fresh_temp_dir("backup");
    const auto live = dir / "live.sqlite";
    Writer writer(live, 100000, 16);
    for (int i = 0; i < 200; ++i) {
        ASSERT_TRUE(writer.submit(insert_session(i)));
    }
    writer.wait_idle();
    std::atomic<bool> stop{false};
    std::thread load([&] {
        for (int i = 200; !stop; ++i) {
            if (!writer.submit(insert_session(i))) {
                break;
            }
            std::this_thread::yield();
        }
    });
    const auto result = backup_database(live, dir / "copy.sqlite");
    stop = true;
    load.join();
    writer.stop();

    EXPECT_EQ(result.file, dir / "copy.sqlite");
    EXPECT_GT(result.bytes, 0U);
    EXPECT_EQ(result.schema_version, static_cast<int>(embedded_migrations().size()));
    // At least what was committed before it began, at most what was after.
    const int copied = rows_in(dir / "copy.sqlite", "sessions");
    EXPECT_GE(copied, 200);
    EXPECT_LE(copied, rows_in(live, "sessions"));
    EXPECT_EQ(integrity_check(dir / "copy.sqlite"), "ok");
    // One self-contained file: a rollback journal, nothing left beside it.
    SQLite::Database copy((dir / "copy.sqlite").string(), SQLite::OPEN_READONLY);
    EXPECT_EQ(copy.execAndGet("PRAGMA journal_mode").getString(), "delete");
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        const auto name = entry.path().filename().string();
        EXPECT_TRUE(name.rfind("live.sqlite", 0) == 0 || name == "copy.sqlite") << name;
    }
}

TEST(Backup, NeverOverwritesAFile)
{
    const auto dir = clicker::testing::fresh_temp_dir("backup");
    const auto live = dir / "live.sqlite";
    {
        Writer writer(live, 10);
    }
    std::ofstream(dir / "taken.sqlite") << "an older backup";
    try {
        (void)backup_database(live, dir / "taken.sqlite");
        FAIL() << "overwrote a file";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("already exists"), std::string::npos) << e.what();
    }
    std::ifstream in(dir / "taken.sqlite");
    std::string text;
    std::getline(in, text);
    EXPECT_EQ(text, "an older backup");
}

TEST(Backup, AMissingSourceFailsAndLeavesNothing)
{
    const auto dir = clicker::testing::fresh_temp_dir("backup");
    EXPECT_THROW((void)backup_database(dir / "none.sqlite", dir / "copy.sqlite"), std::runtime_error);
    EXPECT_TRUE(std::filesystem::is_empty(dir));
}

TEST(Backup, ACorruptSourceIsNotABackup)
{
    const auto dir = clicker::testing::fresh_temp_dir("backup");
    const auto live = dir / "live.sqlite";
    {
        Writer writer(live, 10000);
        for (int i = 0; i < 2000; ++i) {
            ASSERT_TRUE(writer.submit(insert_session(i)));
        }
    }
    {
        // Zero a page in the middle of the file: a b-tree page of the table.
        SQLite::Database db(live.string(), SQLite::OPEN_READWRITE);
        db.exec("PRAGMA journal_mode = DELETE");
    }
    const auto size = std::filesystem::file_size(live);
    ASSERT_GT(size, 8 * 4096U);
    std::fstream f(live, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(static_cast<std::streamoff>(size / 4096 / 2 * 4096));
    const std::string zeros(4096, '\0');
    f.write(zeros.data(), static_cast<std::streamsize>(zeros.size()));
    f.close();
    try {
        (void)backup_database(live, dir / "copy.sqlite");
        FAIL() << "a corrupt copy counted as a backup";
    } catch (const std::runtime_error& e) {
        // integrity_check's report, or SQLite failing on the page first.
        const std::string what = e.what();
        EXPECT_TRUE(what.find("integrity_check") != std::string::npos || what.find("malformed") != std::string::npos)
            << what;
    }
    EXPECT_FALSE(std::filesystem::exists(dir / "copy.sqlite"));
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        EXPECT_EQ(entry.path().filename().string().find(".partial"), std::string::npos) << entry.path();
    }
}

TEST(DatabaseContents, CountsEveryTableAndEachStudysParticipantsByStatus)
{
    const auto dir = clicker::testing::fresh_temp_dir("contents");
    const auto file = dir / "db.sqlite";
    {
        auto db = open_database(file, Access::read_write);
        const char* rows[][3] = {
            {"a", "nfs", "completed"}, {"b", "nfs", "completed"}, {"c", "nfs", "active"}, {"d", "aa", "declined"}};
        for (const auto& r : rows) {
            db->exec(std::string("INSERT INTO participants (participant_id, token, study, source, seed, status, "
                                 "created_us, last_active_us) VALUES ('") +
                     r[0] + "', 't" + r[0] + "', '" + r[1] + "', 'direct', 1, '" + r[2] + "', 1, 1700000000000000)");
        }
    }
    const auto contents = read_contents(file);
    ASSERT_EQ(contents.studies.size(), 2U);
    EXPECT_EQ(contents.studies[0].study, "aa");
    EXPECT_EQ(contents.studies[1].study, "nfs");
    EXPECT_EQ(contents.studies[1].total(), 3);
    EXPECT_EQ(contents.studies[1].by_status.at("completed"), 2);
    ASSERT_TRUE(contents.last_activity_us.has_value());
    EXPECT_EQ(*contents.last_activity_us, 1700000000000000);
    bool saw_participants = false;
    for (const auto& [table, rows] : contents.tables) {
        if (table == "participants") {
            saw_participants = true;
            EXPECT_EQ(rows, 4);
        }
    }
    EXPECT_TRUE(saw_participants);
    const std::string text = describe(contents);
    EXPECT_NE(text.find("study nfs: 3 participants (1 active, 2 completed)"), std::string::npos) << text;
    EXPECT_NE(text.find("last participant activity: 2023-11-14 22:13:20 UTC"), std::string::npos) << text;
    EXPECT_NE(text.find(" participants 4,"), std::string::npos) << text;
}
