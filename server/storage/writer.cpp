#include "server/storage/writer.hpp"

#include "server/storage/database.hpp"
#include "server/storage/spin_wait.hpp"

#include <SQLiteCpp/Database.h>
#include <SQLiteCpp/Transaction.h>
#include <spdlog/spdlog.h>
#include <sqlite3.h>

#include <algorithm>
#include <stdexcept>
#include <chrono>
#include <utility>
#include <vector>

namespace clicker::storage {

namespace {

// SQLite's answers that are about the file, not about a job's rows.
bool refused_by_the_file(const SQLite::Exception& e)
{
    switch (e.getErrorCode() & 0xff) {
    case SQLITE_BUSY:
    case SQLITE_LOCKED:
    case SQLITE_FULL:
    case SQLITE_IOERR:
    case SQLITE_READONLY:
    case SQLITE_CANTOPEN:
    case SQLITE_PROTOCOL:
        return true;
    default:
        return false;
    }
}

} // namespace

Writer::Writer(const std::filesystem::path& file, std::size_t queue_capacity, std::size_t max_batch, Commit commit,
               std::size_t commit_every)
    : db_(open_database(file, Access::read_write)), capacity_(queue_capacity), max_batch_(max_batch), commit_(commit),
      commit_every_(commit_every == 0 ? 1 : commit_every), statements_(std::make_unique<StatementCache>(*db_))
{
    if (commit_ == Commit::long_transaction) {
        // A long transaction spills dirty pages to the WAL once SQLite's
        // default 2 MiB cache is full; 256 MiB keeps thousands of jobs in memory.
        db_->exec("PRAGMA cache_size = -262144");
        // Each batch runs in a savepoint, whose undo journal would otherwise
        // spill to a temporary file past 64 KiB.
        db_->exec("PRAGMA temp_store = MEMORY");
    }
    thread_ = std::thread([this] { run(); });
}

Writer::~Writer() { stop(); }

void Writer::route_completions(CompletionRoute route)
{
    std::lock_guard lock(mutex_);
    route_ = std::move(route);
}

void Writer::inject_faults(std::function<std::optional<std::string>()> fault)
{
    std::lock_guard lock(mutex_);
    fault_ = std::move(fault);
}

bool Writer::submit(WriteJob job)
{
    {
        std::lock_guard lock(mutex_);
        if (stopping_ || queue_.size() >= capacity_) {
            ++stats_.rejected_jobs;
            return false;
        }
        if (route_.hold && job.done && job.awaited) {
            // The hold is taken here, in submission order; the completion
            // hands its closure on, so the writer thread keeps none of it.
            auto done = std::make_shared<std::function<void(bool, const std::string&)>>(std::move(job.done));
            job.done = [post = route_.post_held, hold = route_.hold(), done](bool ok, const std::string& error) mutable {
                post(hold, [done = std::move(done), ok, error] { (*done)(ok, error); });
            };
        }
        queue_.push_back(std::move(job));
        queued_.store(queue_.size(), std::memory_order_release);
        stats_.queued_max = std::max(stats_.queued_max, queue_.size());
    }
    wake_.notify_one();
    return true;
}

void Writer::wait_idle()
{
    wake_.notify_one(); // rows nobody waits for may not have woken it
    std::unique_lock lock(mutex_);
    idle_.wait(lock, [this] { return queue_.empty() && !running_; });
}

void Writer::stop()
{
    {
        std::lock_guard lock(mutex_);
        stopping_ = true;
    }
    wake_.notify_one();
    if (thread_.joinable()) {
        thread_.join();
        commit_open_transaction(); // the thread has drained the queue
    }
}

void Writer::commit_open_transaction()
{
    if (!in_transaction_) {
        return;
    }
    in_transaction_ = false;
    const std::size_t jobs = std::exchange(uncommitted_jobs_, 0);
    try {
        db_->exec("COMMIT");
        std::lock_guard lock(mutex_);
        ++stats_.transactions;
    } catch (const std::exception& e) {
        try {
            db_->exec("ROLLBACK");
        } catch (const std::exception&) {
        }
        // The completions have run already: the loss must show in the log,
        // in the stats and in healthy(), for good. (A full disk shows here
        // first; the rows written after it then fail their foreign keys.)
        spdlog::error("the database refused to commit {} writes, which are lost: {}", jobs, e.what());
        std::lock_guard lock(mutex_);
        commit_failed_ = true;
        const std::size_t lost = std::min(jobs, stats_.committed_jobs);
        stats_.committed_jobs -= lost;
        stats_.failed_jobs += lost;
    }
}

void Writer::run_in_savepoints(std::deque<WriteJob>& batch)
{
    std::vector<std::pair<WriteJob*, std::string>> outcomes; // error text empty = ok
    outcomes.reserve(batch.size());
    const StatementCacheScope use_cache(*statements_);
    try {
        if (!in_transaction_) {
            db_->exec("BEGIN");
            in_transaction_ = true;
        }
        db_->exec("SAVEPOINT batch");
    } catch (const std::exception& e) {
        for (auto& job : batch) {
            outcomes.emplace_back(&job, e.what());
        }
        record(outcomes, 0);
        return;
    }
    bool batch_ok = true;
    try {
        for (auto& job : batch) {
            job.apply(*db_);
        }
        db_->exec("RELEASE batch");
        for (auto& job : batch) {
            outcomes.emplace_back(&job, std::string{});
        }
    } catch (const std::exception&) {
        batch_ok = false;
    }
    if (!batch_ok) {
        // As run_batch: one bad job must not lose the others.
        bool rolled_back = true;
        try {
            db_->exec("ROLLBACK TO batch");
            db_->exec("RELEASE batch");
        } catch (const std::exception&) {
            rolled_back = false;
        }
        for (auto& job : batch) {
            if (!rolled_back) {
                outcomes.emplace_back(&job, "the database could not roll back a failed write");
                continue;
            }
            try {
                db_->exec("SAVEPOINT job");
                try {
                    job.apply(*db_);
                } catch (...) {
                    db_->exec("ROLLBACK TO job");
                    db_->exec("RELEASE job");
                    throw;
                }
                db_->exec("RELEASE job");
                outcomes.emplace_back(&job, std::string{});
            } catch (const std::exception& e) {
                outcomes.emplace_back(&job, std::string(e.what()).empty() ? "write failed" : e.what());
            }
        }
    }
    uncommitted_jobs_ += batch.size();
    // Counted first, so that a failing commit can move these jobs to failed.
    record(outcomes, 0);
    if (uncommitted_jobs_ >= commit_every_) {
        commit_open_transaction();
    }
}

void Writer::record(const std::vector<std::pair<WriteJob*, std::string>>& outcomes, std::size_t transactions,
                    std::int64_t took_us)
{
    {
        std::lock_guard lock(mutex_);
        stats_.transactions += transactions;
        if (took_us >= 0) {
            stats_.commit_latency.add(took_us);
        }
        std::size_t failed = 0;
        for (const auto& outcome : outcomes) {
            failed += outcome.second.empty() ? 0 : 1;
        }
        stats_.committed_jobs += outcomes.size() - failed;
        stats_.failed_jobs += failed;
        // One job failing alone is bad input; every job of a batch failing
        // means the file or disk is in trouble, which /healthz reports.
        if (!outcomes.empty()) {
            healthy_ = failed < outcomes.size();
        }
    }
    for (const auto& [job, error] : outcomes) {
        if (job->done) {
            job->done(error.empty(), error);
        }
    }
}

void Writer::throw_injected_fault() const
{
    // Read without the lock: set once before the first submit.
    if (fault_) {
        if (const auto message = fault_()) {
            throw SQLite::Exception(*message, SQLITE_FULL);
        }
    }
}

WriterStats Writer::stats() const
{
    std::lock_guard lock(mutex_);
    WriterStats s = stats_;
    s.queued = queue_.size();
    return s;
}

bool Writer::healthy() const
{
    std::lock_guard lock(mutex_);
    // A batch that has run for seconds is waiting for the disk or for another
    // process's lock: the rows behind it are not stored, so say so now
    // rather than after busy_timeout.
    const bool stalled = running_ && std::chrono::steady_clock::now() - batch_started_ > stall_limit;
    return healthy_ && !commit_failed_ && !stalled;
}

void Writer::run()
{
    for (;;) {
        std::deque<WriteJob> batch;
        {
            std::unique_lock lock(mutex_);
            if (commit_ == Commit::long_transaction && queue_.empty() && !stopping_) {
                // A simulation's next job is usually microseconds away (spin_wait.hpp).
                lock.unlock();
                spin_until([this] { return queued_.load(std::memory_order_acquire) > 0; },
                           std::chrono::microseconds(200));
                lock.lock();
            }
            wake_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
            if (queue_.empty()) {
                return; // stopping and drained
            }
            // Take what is waiting, up to max_batch_: one commit for many rows
            // is what makes SQLite fast (one fsync-free WAL append per batch).
            while (!queue_.empty() && batch.size() < max_batch_) {
                batch.push_back(std::move(queue_.front()));
                queue_.pop_front();
            }
            queued_.store(queue_.size(), std::memory_order_release);
            running_ = true;
            batch_started_ = std::chrono::steady_clock::now();
        }
        if (commit_ == Commit::long_transaction) {
            run_in_savepoints(batch);
        } else {
            run_batch(batch);
        }
        batch.clear(); // the jobs' closures go before wait_idle() returns
        {
            std::lock_guard lock(mutex_);
            running_ = false;
        }
        idle_.notify_all();
    }
}

void Writer::run_batch(std::deque<WriteJob>& batch)
{
    std::vector<std::pair<WriteJob*, std::string>> outcomes; // error text empty = ok
    outcomes.reserve(batch.size());
    const StatementCacheScope use_cache(*statements_);
    const auto began = std::chrono::steady_clock::now();
    bool batch_ok = true;
    try {
        SQLite::Transaction tx(*db_);
        for (auto& job : batch) {
            job.apply(*db_);
        }
        throw_injected_fault();
        tx.commit();
        for (auto& job : batch) {
            outcomes.emplace_back(&job, std::string{});
        }
    } catch (const SQLite::Exception& e) {
        batch_ok = false;
        if (refused_by_the_file(e)) {
            // The file, the disk or another process refused the whole
            // transaction: redoing each job alone would wait busy_timeout
            // per job and fail the same way. The callers retry.
            for (auto& job : batch) {
                outcomes.emplace_back(&job, e.what());
            }
            record(outcomes, 1);
            return;
        }
    } catch (const std::exception&) {
        batch_ok = false;
    }
    if (!batch_ok) {
        // One bad job must not lose the others: redo each in its own transaction.
        outcomes.clear();
        for (auto& job : batch) {
            try {
                SQLite::Transaction tx(*db_);
                job.apply(*db_);
                throw_injected_fault();
                tx.commit();
                outcomes.emplace_back(&job, std::string{});
            } catch (const std::exception& e) {
                outcomes.emplace_back(&job, std::string(e.what()).empty() ? "write failed" : e.what());
            }
        }
    }
    const auto took = std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() - began);
    record(outcomes, batch_ok ? 1 : batch.size(), took.count());
}

} // namespace clicker::storage
