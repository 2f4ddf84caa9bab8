#include "server/storage/writer.hpp"

#include "temp_dir.hpp"

#include <SQLiteCpp/Database.h>
#include <gtest/gtest.h>

#include <atomic>
#include <future>

using namespace clicker::storage;

namespace {
WriteJob insert_session(const std::string& id, std::function<void(bool, const std::string&)> done = {})
{
    return WriteJob{[id](SQLite::Database& db) {
                        db.exec("INSERT INTO sessions VALUES ('" + id + "', 's', 'e', 1, 1, 1000, 0)");
                    },
                    std::move(done)};
}
} // namespace

TEST(Writer, CommitsBeforeCallingDone)
{
    const auto dir = clicker::testing::fresh_temp_dir("writer");
    const auto file = dir / "w.sqlite";
    Writer writer(file, 1000);
    std::promise<bool> committed;
    ASSERT_TRUE(writer.submit(insert_session("a", [&](bool ok, const std::string&) {
        // Another connection must already see the row when done runs.
        SQLite::Database reader(file.string(), SQLite::OPEN_READONLY);
        committed.set_value(ok && reader.execAndGet("SELECT count(*) FROM sessions").getInt() == 1);
    })));
    EXPECT_TRUE(committed.get_future().get());
}

TEST(Writer, ABadJobFailsAloneAndTheOthersAreKept)
{
    const auto dir = clicker::testing::fresh_temp_dir("writer");
    const auto file = dir / "w.sqlite";
    std::atomic<int> ok{0};
    std::atomic<int> failed{0};
    {
        Writer writer(file, 1000);
        auto count = [&](bool success, const std::string&) { ++(success ? ok : failed); };
        for (int i = 0; i < 50; ++i) {
            ASSERT_TRUE(writer.submit(insert_session("s" + std::to_string(i), count)));
            if (i == 25) {
                ASSERT_TRUE(writer.submit(insert_session("s0", count))); // duplicate primary key
            }
        }
        writer.stop(); // drains the queue
        EXPECT_TRUE(writer.healthy());
    }
    EXPECT_EQ(ok.load(), 50);
    EXPECT_EQ(failed.load(), 1);
    SQLite::Database db(file.string(), SQLite::OPEN_READONLY);
    EXPECT_EQ(db.execAndGet("SELECT count(*) FROM sessions").getInt(), 50);
}

TEST(Writer, AFullQueueRefusesInsteadOfGrowing)
{
    const auto dir = clicker::testing::fresh_temp_dir("writer");
    Writer writer(dir / "w.sqlite", 2);
    std::promise<void> release;
    auto gate = release.get_future().share();
    // The first job blocks the writer thread, so the queue fills behind it.
    std::promise<void> started;
    ASSERT_TRUE(writer.submit(WriteJob{[&, gate](SQLite::Database&) {
                                           started.set_value();
                                           gate.wait();
                                       },
                                       {}}));
    started.get_future().wait();
    EXPECT_TRUE(writer.submit(insert_session("a")));
    EXPECT_TRUE(writer.submit(insert_session("b")));
    EXPECT_FALSE(writer.submit(insert_session("c")));
    release.set_value();
    writer.stop();
    EXPECT_EQ(writer.stats().committed_jobs, 3u);
    EXPECT_FALSE(writer.submit(insert_session("late"))); // stopped
}
