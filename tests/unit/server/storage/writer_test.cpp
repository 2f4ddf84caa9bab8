#include "server/storage/writer.hpp"

#include "support/temp_dir.hpp"

#include <SQLiteCpp/Database.h>
#include <gtest/gtest.h>

#include <atomic>
#include <cstdint>
#include <functional>
#include <future>
#include <mutex>
#include <string>
#include <thread>
#include <utility>
#include <vector>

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
    EXPECT_EQ(writer.stats().queued_max, 2u); // the peak a load test reads: never above the capacity
    release.set_value();
    writer.stop();
    EXPECT_EQ(writer.stats().committed_jobs, 3u);
    EXPECT_EQ(writer.stats().queued, 0u);
    EXPECT_EQ(writer.stats().queued_max, 2u);
    EXPECT_FALSE(writer.submit(insert_session("late"))); // stopped
}

// A job that keeps the writer thread busy until released, so that the jobs
// queued behind it run as one batch.
struct Gate {
    std::promise<void> release;
    std::promise<void> started;
    WriteJob job()
    {
        return WriteJob{[this, gate = release.get_future().share()](SQLite::Database&) {
                            started.set_value();
                            gate.wait();
                        },
                        {}};
    }
};

// clicker simulate's writer: each batch in a savepoint of one long
// transaction that commits every `commit_every` jobs, and at stop().
TEST(LongTransactionWriter, CommitsEveryNJobsAndAtStop)
{
    const auto dir = clicker::testing::fresh_temp_dir("writer");
    const auto file = dir / "w.sqlite";
    const auto committed_rows = [&] {
        SQLite::Database reader(file.string(), SQLite::OPEN_READONLY);
        return reader.execAndGet("SELECT count(*) FROM sessions").getInt();
    };
    Writer writer(file, 1000, 512, Writer::Commit::long_transaction, 3);
    std::atomic<int> done{0};
    const auto count = [&](bool ok, const std::string&) { done += ok ? 1 : 0; };
    ASSERT_TRUE(writer.submit(insert_session("a", count)));
    ASSERT_TRUE(writer.submit(insert_session("b", count)));
    writer.wait_idle();
    EXPECT_EQ(done.load(), 2); // completions follow the savepoint...
    EXPECT_EQ(committed_rows(), 0); // ...not the commit
    ASSERT_TRUE(writer.submit(insert_session("c", count)));
    writer.wait_idle();
    EXPECT_EQ(committed_rows(), 3); // the third job reached commit_every
    ASSERT_TRUE(writer.submit(insert_session("d", count)));
    writer.stop(); // runs and commits what is left
    EXPECT_EQ(done.load(), 4);
    EXPECT_EQ(committed_rows(), 4);
    EXPECT_EQ(writer.stats().committed_jobs, 4U);
    EXPECT_EQ(writer.stats().transactions, 2U);
    EXPECT_TRUE(writer.healthy());
}

TEST(LongTransactionWriter, ABadJobFailsAloneAndItsBatchIsKept)
{
    const auto dir = clicker::testing::fresh_temp_dir("writer");
    const auto file = dir / "w.sqlite";
    std::atomic<int> ok{0};
    std::atomic<int> failed{0};
    std::string error;
    {
        Writer writer(file, 1000, 512, Writer::Commit::long_transaction);
        Gate gate;
        ASSERT_TRUE(writer.submit(gate.job()));
        gate.started.get_future().wait();
        const auto count = [&](bool success, const std::string& why) {
            ++(success ? ok : failed);
            if (!success) {
                error = why;
            }
        };
        // One batch: the savepoint fails, and each job is redone alone.
        ASSERT_TRUE(writer.submit(insert_session("a", count)));
        ASSERT_TRUE(writer.submit(insert_session("b", count)));
        ASSERT_TRUE(writer.submit(insert_session("a", count))); // duplicate primary key
        ASSERT_TRUE(writer.submit(insert_session("c", count)));
        gate.release.set_value();
        writer.stop();
        EXPECT_TRUE(writer.healthy());
        EXPECT_EQ(writer.stats().failed_jobs, 1U);
    }
    EXPECT_EQ(ok.load(), 3);
    EXPECT_EQ(failed.load(), 1);
    EXPECT_NE(error.find("UNIQUE"), std::string::npos) << error;
    SQLite::Database db(file.string(), SQLite::OPEN_READONLY);
    EXPECT_EQ(db.execAndGet("SELECT group_concat(session_id, '') FROM (SELECT session_id FROM sessions ORDER BY 1)")
                  .getString(),
              "abc");
}

// Under virtual time, awaited completions go through the route, each under
// the hold taken as it was queued; a row nobody waits for completes on the
// writer thread, as always.
TEST(Writer, RoutesAwaitedCompletionsUnderHoldsTakenOnSubmit)
{
    const auto dir = clicker::testing::fresh_temp_dir("writer");
    Writer writer(dir / "w.sqlite", 1000);
    std::mutex mutex;
    std::vector<std::pair<std::uint64_t, std::function<void()>>> posted;
    std::uint64_t next_hold = 1;
    writer.route_completions({[&] { return next_hold++; },
                              [&](std::uint64_t hold, std::function<void()> fn) {
                                  const std::lock_guard lock(mutex);
                                  posted.emplace_back(hold, std::move(fn));
                              }});
    std::string order;
    std::thread::id row_thread;
    ASSERT_TRUE(writer.submit(insert_session("a", [&](bool ok, const std::string&) { order += ok ? "a" : "!"; })));
    WriteJob row = insert_session("b", [&](bool, const std::string&) { row_thread = std::this_thread::get_id(); });
    row.awaited = false;
    ASSERT_TRUE(writer.submit(std::move(row)));
    ASSERT_TRUE(writer.submit(insert_session("c", [&](bool ok, const std::string&) { order += ok ? "c" : "!"; })));
    writer.wait_idle();
    EXPECT_EQ(next_hold, 3U); // two holds, none for the row
    EXPECT_NE(row_thread, std::thread::id{});
    EXPECT_NE(row_thread, std::this_thread::get_id());
    EXPECT_EQ(order, ""); // nothing awaited ran on the writer thread
    ASSERT_EQ(posted.size(), 2U);
    EXPECT_EQ(posted[0].first, 1U);
    EXPECT_EQ(posted[1].first, 2U);
    for (auto& [hold, fn] : posted) {
        fn();
    }
    EXPECT_EQ(order, "ac");
    writer.stop();
}

// The writer keeps prepared statements between jobs; a job must see a fresh
// statement (reset, no bindings left over), and a nested use of the same SQL
// or a use outside the writer gets a statement of its own.
TEST(PreparedStatement, TheWriterReusesAStatementResetBetweenJobs)
{
    const auto dir = clicker::testing::fresh_temp_dir("writer");
    const auto file = dir / "w.sqlite";
    static constexpr const char* insert = "INSERT INTO sessions VALUES (?, 's', 'e', 1, 1, ?, 0)";
    std::vector<const SQLite::Statement*> seen;
    int nested = 0;
    int nested_shared = 0;
    {
        Writer writer(file, 1000, 512, Writer::Commit::long_transaction);
        Gate gate; // the three jobs run as one batch
        ASSERT_TRUE(writer.submit(gate.job()));
        gate.started.get_future().wait();
        for (int i = 0; i < 3; ++i) {
            ASSERT_TRUE(writer.submit({[&, i](SQLite::Database& db) {
                                           Prepared s(db, insert);
                                           seen.push_back(&*s);
                                           s->bind(1, "id" + std::to_string(i));
                                           if (i != 1) {
                                               s->bind(2, 1000); // job 1 leaves ?2 unbound: NULL, refused
                                           }
                                           if (i == 2) {
                                               Prepared inner(db, insert);
                                               ++nested;
                                               nested_shared += &*inner == &*s ? 1 : 0;
                                           }
                                           s->exec();
                                       },
                                       {}}));
        }
        gate.release.set_value();
        writer.stop();
        EXPECT_EQ(writer.stats().failed_jobs, 1U); // job 1: step_interval_ms NOT NULL
    }
    ASSERT_GE(seen.size(), 3U);
    EXPECT_EQ(seen[0], seen[2]); // the cached statement came back
    EXPECT_GE(nested, 1); // the failed batch is redone job by job, so job 2 ran twice
    EXPECT_EQ(nested_shared, 0);
    SQLite::Database db(file.string(), SQLite::OPEN_READWRITE);
    EXPECT_EQ(db.execAndGet("SELECT group_concat(session_id) FROM sessions").getString(), "id0,id2");
    Prepared outside(db, "SELECT count(*) FROM sessions");
    ASSERT_TRUE(outside->executeStep());
    EXPECT_EQ(outside->getColumn(0).getInt(), 2);
}
