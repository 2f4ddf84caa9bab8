#pragma once
// The one writer of the SQLite file. Everything that stores data hands the
// writer a job; a dedicated thread runs queued jobs in batched transactions,
// so no I/O thread ever waits on the disk and SQLITE_BUSY cannot happen.
// A job's completion runs (on the writer thread) only after its transaction
// committed; callers post from there back to their own strand.

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

namespace SQLite {
class Database;
}

namespace clicker::storage {

struct WriteJob {
    // Runs inside a transaction; throw to fail this job (its work is rolled back).
    std::function<void(SQLite::Database&)> apply;
    // Called after commit (ok = true) or failure (ok = false, error says why).
    std::function<void(bool ok, const std::string& error)> done;
};

struct WriterStats {
    std::size_t committed_jobs = 0;
    std::size_t failed_jobs = 0;
    std::size_t transactions = 0;
    std::size_t queued = 0;
};

class Writer {
public:
    // Opens the database read-write (applying migrations); throws on failure.
    Writer(const std::filesystem::path& file, std::size_t queue_capacity, std::size_t max_batch = 512);
    ~Writer();
    Writer(const Writer&) = delete;
    Writer& operator=(const Writer&) = delete;

    // Queues a job. Returns false (and drops nothing already queued) when the
    // queue is full or the writer has stopped: the caller must report it.
    [[nodiscard]] bool submit(WriteJob job);

    // Runs every queued job, then stops the thread. Idempotent.
    void stop();

    [[nodiscard]] WriterStats stats() const;
    [[nodiscard]] bool healthy() const;

private:
    void run();
    void run_batch(std::deque<WriteJob>& batch);

    std::unique_ptr<SQLite::Database> db_;
    const std::size_t capacity_;
    const std::size_t max_batch_;
    mutable std::mutex mutex_;
    std::condition_variable wake_;
    std::deque<WriteJob> queue_;
    bool stopping_ = false;
    bool healthy_ = true;
    WriterStats stats_;
    std::thread thread_;
};

} // namespace clicker::storage
