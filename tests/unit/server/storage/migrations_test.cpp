#include "server/storage/migrations.hpp"

#include "server/storage/database.hpp"
#include "support/temp_dir.hpp"

#include <SQLiteCpp/Database.h>
#include <gtest/gtest.h>

using namespace clicker::storage;

TEST(Migrations, FreshDatabaseGetsEverySchemaVersion)
{
    const auto dir = clicker::testing::fresh_temp_dir("migrations");
    SQLite::Database db((dir / "a.sqlite").string(), SQLite::OPEN_READWRITE | SQLite::OPEN_CREATE);
    const int n = static_cast<int>(embedded_migrations().size());
    EXPECT_EQ(apply_migrations(db, embedded_migrations()), n);
    EXPECT_EQ(schema_version(db), n);
    EXPECT_TRUE(db.tableExists("sessions"));
    EXPECT_TRUE(db.tableExists("steps"));
    EXPECT_TRUE(db.tableExists("feedback"));
}

TEST(Migrations, AlreadyMigratedDatabaseIsLeftAlone)
{
    const auto dir = clicker::testing::fresh_temp_dir("migrations");
    const auto file = (dir / "a.sqlite").string();
    {
        SQLite::Database db(file, SQLite::OPEN_READWRITE | SQLite::OPEN_CREATE);
        apply_migrations(db, embedded_migrations());
        db.exec("INSERT INTO sessions VALUES ('s1', 'study', 'env', 7, 1, 1000, 123)");
    }
    SQLite::Database db(file, SQLite::OPEN_READWRITE);
    EXPECT_EQ(apply_migrations(db, embedded_migrations()), 0);
    EXPECT_EQ(db.execAndGet("SELECT count(*) FROM sessions").getInt(), 1);
}

TEST(Migrations, AppliesOnlyTheNewOnesInOrder)
{
    const auto dir = clicker::testing::fresh_temp_dir("migrations");
    SQLite::Database db((dir / "a.sqlite").string(), SQLite::OPEN_READWRITE | SQLite::OPEN_CREATE);
    std::vector<Migration> list{{1, "0001_a.sql", "CREATE TABLE a (x INTEGER);"}};
    EXPECT_EQ(apply_migrations(db, list), 1);
    list.push_back({2, "0002_b.sql", "ALTER TABLE a ADD COLUMN y TEXT; CREATE TABLE b (z INTEGER);"});
    EXPECT_EQ(apply_migrations(db, list), 1);
    EXPECT_EQ(schema_version(db), 2);
    EXPECT_TRUE(db.tableExists("b"));
}

TEST(Migrations, AFailingMigrationRollsBackAndStopsAtTheLastGoodVersion)
{
    const auto dir = clicker::testing::fresh_temp_dir("migrations");
    SQLite::Database db((dir / "a.sqlite").string(), SQLite::OPEN_READWRITE | SQLite::OPEN_CREATE);
    const std::vector<Migration> list{{1, "0001_a.sql", "CREATE TABLE a (x INTEGER);"},
                                      {2, "0002_bad.sql", "CREATE TABLE half (x INTEGER); SELECT * FROM nowhere;"}};
    EXPECT_THROW(apply_migrations(db, list), std::runtime_error);
    EXPECT_EQ(schema_version(db), 1);
    EXPECT_FALSE(db.tableExists("half")); // the failed migration left nothing behind
}

TEST(Migrations, RefusesGapsAndNewerDatabases)
{
    const auto dir = clicker::testing::fresh_temp_dir("migrations");
    SQLite::Database db((dir / "a.sqlite").string(), SQLite::OPEN_READWRITE | SQLite::OPEN_CREATE);
    EXPECT_THROW(apply_migrations(db, {{2, "0002_x.sql", "SELECT 1;"}}), std::runtime_error);
    db.exec("PRAGMA user_version = 99");
    EXPECT_THROW(apply_migrations(db, embedded_migrations()), std::runtime_error);
}

TEST(Database, OpenSetsThePragmasEveryConnectionNeeds)
{
    const auto dir = clicker::testing::fresh_temp_dir("migrations");
    auto db = open_database(dir / "sub" / "c.sqlite", Access::read_write);
    EXPECT_EQ(db->execAndGet("PRAGMA journal_mode").getString(), "wal");
    EXPECT_EQ(db->execAndGet("PRAGMA foreign_keys").getInt(), 1);
    EXPECT_EQ(db->execAndGet("PRAGMA synchronous").getInt(), 1); // NORMAL
    EXPECT_EQ(schema_version(*db), static_cast<int>(embedded_migrations().size()));
    EXPECT_THROW(static_cast<void>(open_database(dir / "missing.sqlite", Access::read_only)), std::runtime_error);
}
