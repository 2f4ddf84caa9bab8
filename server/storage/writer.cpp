#include "server/storage/writer.hpp"

#include "server/storage/database.hpp"

#include <SQLiteCpp/Database.h>
#include <SQLiteCpp/Transaction.h>

#include <vector>

namespace clicker::storage {

Writer::Writer(const std::filesystem::path& file, std::size_t queue_capacity, std::size_t max_batch)
    : db_(open_database(file, Access::read_write)), capacity_(queue_capacity), max_batch_(max_batch)
{
    thread_ = std::thread([this] { run(); });
}

Writer::~Writer() { stop(); }

bool Writer::submit(WriteJob job)
{
    {
        std::lock_guard lock(mutex_);
        if (stopping_ || queue_.size() >= capacity_) {
            return false;
        }
        queue_.push_back(std::move(job));
    }
    wake_.notify_one();
    return true;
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
    return healthy_;
}

void Writer::run()
{
    for (;;) {
        std::deque<WriteJob> batch;
        {
            std::unique_lock lock(mutex_);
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
        }
        run_batch(batch);
    }
}

void Writer::run_batch(std::deque<WriteJob>& batch)
{
    std::vector<std::pair<WriteJob*, std::string>> outcomes; // error text empty = ok
    outcomes.reserve(batch.size());
    bool batch_ok = true;
    try {
        SQLite::Transaction tx(*db_);
        for (auto& job : batch) {
            job.apply(*db_);
        }
        tx.commit();
        for (auto& job : batch) {
            outcomes.emplace_back(&job, std::string{});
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
                tx.commit();
                outcomes.emplace_back(&job, std::string{});
            } catch (const std::exception& e) {
                outcomes.emplace_back(&job, std::string(e.what()).empty() ? "write failed" : e.what());
            }
        }
    }
    {
        std::lock_guard lock(mutex_);
        stats_.transactions += batch_ok ? 1 : batch.size();
        std::size_t failed = 0;
        for (const auto& outcome : outcomes) {
            failed += outcome.second.empty() ? 0 : 1;
        }
        stats_.committed_jobs += outcomes.size() - failed;
        stats_.failed_jobs += failed;
        // One job failing alone is bad input; every job of a batch failing
        // means the file or disk is in trouble, which /healthz reports.
        healthy_ = failed < outcomes.size();
    }
    for (const auto& [job, error] : outcomes) {
        if (job->done) {
            job->done(error.empty(), error);
        }
    }
}

} // namespace clicker::storage
