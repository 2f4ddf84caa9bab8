#pragma once
// The one writer of the SQLite file. Everything that stores data hands the
// writer a job; a dedicated thread runs queued jobs in batched transactions,
// so no I/O thread ever waits on the disk. Only another process can make a
// write wait (SQLITE_BUSY after busy_timeout): see run_batch.
// A job's completion runs (on the writer thread) only after its transaction
// committed; callers post from there back to their own strand.
//
// clicker simulate writes differently (Commit::long_transaction): each batch
// in a savepoint of one long transaction that commits every `commit_every`
// jobs, and a job's completion follows its savepoint, not a commit. Its
// completions go back to the virtual-time scheduler (route_completions).
// Hundreds of thousands of one-row commits were most of a simulation's wall
// time, and nothing else reads the file meanwhile.

#include "server/storage/commit_latency.hpp"
#include "server/storage/prepared_statement.hpp"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace SQLite {
class Database;
}

namespace clicker::storage {

struct WriteJob {
    // Runs inside a transaction; throw to fail this job (its work is rolled back).
    std::function<void(SQLite::Database&)> apply;
    // Called after commit (ok = true) or failure (ok = false, error says why).
    std::function<void(bool ok, const std::string& error)> done;
    // Whether anything waits for done (an answer, an ack, the next step of
    // the flow). A row of record nobody waits for sets false: its done only
    // logs, always on the writer thread, and a simulation runs on past it.
    bool awaited = true;
};

// Where awaited completions run, when not on the writer thread: hold is
// called on the submitting thread as the job is queued, post_held on the
// writer thread with the completion (session/virtual_writes.hpp).
struct CompletionRoute {
    std::function<std::uint64_t()> hold;
    std::function<void(std::uint64_t, std::function<void()>)> post_held;
};

struct WriterStats {
    std::size_t committed_jobs = 0;
    std::size_t failed_jobs = 0;
    std::size_t rejected_jobs = 0; // submit() refused: the queue was full or the writer stopped
    std::size_t transactions = 0;
    std::size_t queued = 0;
    std::size_t queued_max = 0; // the longest the queue has been since the writer started
    CommitLatency commit_latency; // per batch transaction (Commit::per_batch only)
};

class Writer {
public:
    enum class Commit { per_batch, long_transaction };

    // Opens the database read-write (applying migrations); throws on failure.
    Writer(const std::filesystem::path& file, std::size_t queue_capacity, std::size_t max_batch = 512,
           Commit commit = Commit::per_batch, std::size_t commit_every = 4096);
    ~Writer();
    Writer(const Writer&) = delete;
    Writer& operator=(const Writer&) = delete;

    // Sends awaited completions through `route`. Call before the first submit.
    void route_completions(CompletionRoute route);

    // For the fault tests only (clicker serve --test-write-fault): while
    // `fault` returns a message, every transaction fails with it, as it
    // would on a full disk. Call before the first submit.
    void inject_faults(std::function<std::optional<std::string>()> fault);

    // Queues a job. Returns false (and drops nothing already queued) when the
    // queue is full or the writer has stopped: the caller must report it.
    [[nodiscard]] bool submit(WriteJob job);

    // Blocks until every job queued so far has run and its completion was
    // called (for long_transaction: run, not yet committed).
    void wait_idle();

    // Runs every queued job (and commits), then stops the thread. Idempotent.
    void stop();

    [[nodiscard]] WriterStats stats() const;
    // False while the last batch failed as a whole, a commit was lost, or a
    // batch has waited longer than stall_limit.
    [[nodiscard]] bool healthy() const;
    static constexpr std::chrono::milliseconds stall_limit{2000};

private:
    void run();
    void run_batch(std::deque<WriteJob>& batch);
    void run_in_savepoints(std::deque<WriteJob>& batch);
    // took_us: the batch's time from BEGIN to its last COMMIT; negative: not measured.
    void record(const std::vector<std::pair<WriteJob*, std::string>>& outcomes, std::size_t transactions,
                std::int64_t took_us = -1);
    void commit_open_transaction();
    void throw_injected_fault() const;

    std::unique_ptr<SQLite::Database> db_;
    const std::size_t capacity_;
    const std::size_t max_batch_;
    const Commit commit_;
    const std::size_t commit_every_;
    std::unique_ptr<StatementCache> statements_; // declared after db_: finalised before it closes
    CompletionRoute route_;
    std::function<std::optional<std::string>()> fault_;
    // long_transaction, on the writer thread (and in stop() once it joined):
    bool in_transaction_ = false;     // the long transaction is open
    bool commit_failed_ = false;      // completed jobs were lost
    std::size_t uncommitted_jobs_ = 0;
    mutable std::mutex mutex_;
    std::condition_variable wake_;
    std::condition_variable idle_;
    std::deque<WriteJob> queue_;
    std::atomic<std::size_t> queued_{0}; // queue_.size(), read while spinning unlocked
    bool running_ = false; // a batch is taken and not yet recorded
    std::chrono::steady_clock::time_point batch_started_{};
    bool stopping_ = false;
    bool healthy_ = true;
    WriterStats stats_;
    std::thread thread_;
};

} // namespace clicker::storage
