// A session's writes when the database refuses them: held in order, tried
// again after a growing delay, stored as a prefix (never a row after a
// missing one), every callback once stored, and the trouble reported.
#include "support/temp_dir.hpp"

#include "server/session/session_store.hpp"
#include "server/session/virtual_scheduler.hpp"
#include "server/session/virtual_writes.hpp"
#include "server/storage/writer.hpp"

#include <SQLiteCpp/Database.h>
#include <SQLiteCpp/Statement.h>
#include <gtest/gtest.h>

#include <atomic>

namespace {

using namespace clicker;
using Mode = session::SessionStore::Mode;

class SessionStoreTest : public ::testing::Test {
protected:
    void SetUp() override
    {
        dir_ = clicker::testing::fresh_temp_dir("session-store");
        writer_ = std::make_unique<storage::Writer>(dir_ / "db.sqlite", 1000);
        writer_->inject_faults([this]() -> std::optional<std::string> {
            if (failures_left_.load() > 0) {
                --failures_left_;
                return "database or disk is full (test)";
            }
            return std::nullopt;
        });
        session::route_to_virtual_time(*writer_, scheduler_);
        SQLite::Database db((dir_ / "db.sqlite").string(), SQLite::OPEN_READWRITE);
        db.exec("CREATE TABLE rows (n INTEGER PRIMARY KEY)");
    }
    void TearDown() override { writer_->stop(); }

    static session::SessionStore::Apply row(int n)
    {
        return [n](SQLite::Database& db) {
            SQLite::Statement s(db, "INSERT INTO rows (n) VALUES (?)");
            s.bind(1, n);
            s.exec();
        };
    }
    std::vector<int> stored_rows()
    {
        SQLite::Database db((dir_ / "db.sqlite").string(), SQLite::OPEN_READONLY);
        SQLite::Statement q(db, "SELECT n FROM rows ORDER BY n");
        std::vector<int> out;
        while (q.executeStep()) {
            out.push_back(q.getColumn(0).getInt());
        }
        return out;
    }

    std::filesystem::path dir_;
    session::VirtualScheduler scheduler_;
    std::unique_ptr<storage::Writer> writer_;
    std::atomic<int> failures_left_{0};
    std::atomic<std::int64_t> waiting_{0};
};

} // namespace

TEST_F(SessionStoreTest, RowsRefusedByTheDatabaseAreStoredInOrderOnceItAcceptsThem)
{
    auto shared = std::shared_ptr<session::VirtualScheduler>(&scheduler_, [](auto*) {});
    auto store = std::make_shared<session::SessionStore>(writer_.get(), shared, Mode::ordered, "test", &waiting_);
    std::vector<bool> trouble;
    std::vector<int> confirmed;
    store->on_trouble([&](bool failing) { trouble.push_back(failing); });
    failures_left_ = 7; // the first job, then its isolated retry, fail, and more
    std::int64_t most_waiting = 0;
    for (int n = 1; n <= 5; ++n) {
        store->add(row(n), [&confirmed, n](bool ok) {
            EXPECT_TRUE(ok);
            confirmed.push_back(n);
        });
    }
    // More rows while it retries: they wait behind the refused ones.
    auto timer = scheduler_.make_timer();
    timer->wait_until(scheduler_.now() + std::chrono::milliseconds(300), [&] {
        most_waiting = waiting_.load();
        EXPECT_TRUE(store->failing());
        for (int n = 6; n <= 8; ++n) {
            store->add(row(n), [&confirmed, n](bool) { confirmed.push_back(n); });
        }
    });
    scheduler_.run();
    EXPECT_EQ(stored_rows(), (std::vector<int>{1, 2, 3, 4, 5, 6, 7, 8}));
    EXPECT_EQ(confirmed, (std::vector<int>{1, 2, 3, 4, 5, 6, 7, 8}));
    EXPECT_EQ(trouble, (std::vector<bool>{true, false}));
    EXPECT_GE(most_waiting, 4);
    EXPECT_EQ(waiting_.load(), 0);
    EXPECT_FALSE(store->failing());
}

TEST_F(SessionStoreTest, TheDelayBetweenTriesGrowsToItsLimit)
{
    auto shared = std::shared_ptr<session::VirtualScheduler>(&scheduler_, [](auto*) {});
    auto store = std::make_shared<session::SessionStore>(writer_.get(), shared, Mode::ordered, "test", &waiting_);
    // A full disk fails a try's whole batch at once (no job-by-job redo).
    failures_left_ = 12;
    const auto start = scheduler_.now();
    session::SteadyTime stored_at{};
    store->add(row(1), [&](bool) { stored_at = scheduler_.now(); });
    scheduler_.run();
    // 0.25 + 0.5 + 1 + 2 + 4 + 8 * 7 seconds of waiting before the 13th try.
    EXPECT_EQ(std::chrono::duration_cast<std::chrono::milliseconds>(stored_at - start).count(), 63750);
    EXPECT_EQ(stored_rows(), (std::vector<int>{1}));
}

TEST_F(SessionStoreTest, DirectModeHandsEachRowToTheWriterAtOnce)
{
    auto shared = std::shared_ptr<session::VirtualScheduler>(&scheduler_, [](auto*) {});
    auto store = std::make_shared<session::SessionStore>(writer_.get(), shared, Mode::direct, "test", &waiting_);
    int ok = 0;
    for (int n = 1; n <= 3; ++n) {
        store->add(row(n), [&ok](bool stored) { ok += stored ? 1 : 0; });
    }
    store->add(row(4)); // a row of record
    scheduler_.run();
    writer_->wait_idle();
    EXPECT_EQ(ok, 3);
    EXPECT_EQ(stored_rows(), (std::vector<int>{1, 2, 3, 4}));
}
