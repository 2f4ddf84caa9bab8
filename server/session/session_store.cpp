#include "server/session/session_store.hpp"

#include "server/storage/writer.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <vector>

namespace clicker::session {

SessionStore::SessionStore(storage::Writer* writer, std::shared_ptr<Scheduler> scheduler, Mode mode, std::string label,
                           std::atomic<std::int64_t>* waiting)
    : writer_(writer), scheduler_(std::move(scheduler)), mode_(mode), label_(std::move(label)), waiting_(waiting),
      retry_timer_(scheduler_->make_timer())
{
}

SessionStore::~SessionStore()
{
    if (const auto lost = queued_.size() + in_flight_.size(); lost > 0) {
        // Only when the process stops while the database refuses writes.
        spdlog::error("training session {}: {} rows were never stored (the database refused them until shutdown)",
                      label_, lost);
    }
    if (waiting_) {
        *waiting_ -= held_back_;
    }
}

void SessionStore::add(Apply apply, Stored stored)
{
    if (abandoned_) {
        return;
    }
    Row row{std::make_shared<const Apply>(std::move(apply)), std::move(stored)};
    if (mode_ == Mode::direct) {
        return send_direct(std::move(row));
    }
    queued_.push_back(std::move(row));
    if (failing_) {
        ++held_back_;
        if (waiting_) {
            ++*waiting_;
        }
        return; // the retry timer sends it, behind the rows that failed
    }
    flush();
}

void SessionStore::send_direct(Row row)
{
    storage::WriteJob job;
    job.apply = [apply = std::move(row.apply)](SQLite::Database& db) { (*apply)(db); };
    job.awaited = static_cast<bool>(row.stored);
    if (!row.stored) {
        // A row of record: nothing waits for it; its completion runs on the writer thread.
        job.done = [label = label_](bool ok, const std::string& error) {
            if (!ok) {
                spdlog::error("training session {}: write failed: {}", label, error);
            }
        };
    } else {
        // After the commit the completion hops to the scheduler, handing it
        // the callback (which may hold the session), so the writer thread
        // never keeps the last reference to a session.
        auto stored = std::make_shared<Stored>(std::move(row.stored));
        job.done = [scheduler = scheduler_, stored, label = label_](bool ok, const std::string& error) mutable {
            if (!ok) {
                spdlog::error("training session {}: write failed: {}", label, error);
            }
            auto s = std::move(scheduler);
            s->post([stored = std::move(stored), ok] { (*stored)(ok); });
        };
    }
    if (!writer_ || !writer_->submit(std::move(job))) {
        spdlog::error("training session {}: the write queue is full", label_);
        if (row.stored) {
            scheduler_->post([stored = std::move(row.stored)] { stored(false); });
        }
    }
}

void SessionStore::flush()
{
    if (!in_flight_.empty() || queued_.empty()) {
        return;
    }
    in_flight_ = std::move(queued_);
    queued_.clear();
    std::vector<std::shared_ptr<const Apply>> applies;
    applies.reserve(in_flight_.size());
    for (const auto& row : in_flight_) {
        applies.push_back(row.apply);
    }
    storage::WriteJob job;
    job.apply = [applies = std::move(applies)](SQLite::Database& db) {
        for (const auto& apply : applies) {
            (*apply)(db);
        }
    };
    job.done = [self = shared_from_this()](bool ok, const std::string& error) mutable {
        auto scheduler = self->scheduler_;
        scheduler->post([self = std::move(self), ok, error] { self->on_done(ok, error); });
    };
    if (!writer_ || !writer_->submit(std::move(job))) {
        on_done(false, "the write queue is full");
    }
}

void SessionStore::abandon(std::function<void()> then)
{
    abandoned_ = true;
    retry_timer_->cancel();
    queued_.clear();
    if (waiting_) {
        *waiting_ -= held_back_;
    }
    held_back_ = 0;
    failing_ = false;
    // A job the writer holds already runs before anything queued after
    // `then` (the writer keeps submission order); its outcome is ignored.
    scheduler_->post(std::move(then));
}

void SessionStore::on_done(bool ok, const std::string& error)
{
    if (abandoned_) {
        in_flight_.clear();
        return;
    }
    if (!ok) {
        // The rows go back in front of those queued since, in their order.
        for (auto it = in_flight_.rbegin(); it != in_flight_.rend(); ++it) {
            queued_.push_front(std::move(*it));
        }
        in_flight_.clear();
        return retry_later(error);
    }
    auto done = std::move(in_flight_);
    in_flight_.clear();
    const bool recovered = failing_ && queued_.empty();
    if (recovered) {
        spdlog::info("training session {}: writes succeed again after {} failures", label_, failures_);
        failing_ = false;
        failures_ = 0;
    }
    if (waiting_) {
        *waiting_ -= held_back_;
    }
    held_back_ = failing_ ? static_cast<std::int64_t>(queued_.size()) : 0;
    if (waiting_) {
        *waiting_ += held_back_;
    }
    for (auto& row : done) {
        if (row.stored) {
            row.stored(true);
        }
    }
    if (recovered && trouble_) {
        trouble_(false);
    }
    flush();
}

void SessionStore::retry_later(const std::string& why)
{
    ++failures_;
    if (waiting_) {
        *waiting_ += static_cast<std::int64_t>(queued_.size()) - held_back_;
    }
    held_back_ = static_cast<std::int64_t>(queued_.size());
    // The first failure and then one line in ten: a long outage must not fill the log.
    if (failures_ == 1 || failures_ % 10 == 0) {
        spdlog::warn("training session {}: {} rows not stored yet ({}; try {}), retrying", label_, queued_.size(), why,
                     failures_);
    }
    const auto delay = std::min<std::chrono::milliseconds>(
        max_retry_delay, first_retry_delay * (1LL << std::min(failures_ - 1, 10)));
    retry_timer_->wait_until(scheduler_->now() + delay, [weak = weak_from_this()] {
        if (const auto self = weak.lock()) {
            self->flush();
        }
    });
    if (!failing_) {
        failing_ = true;
        if (trouble_) {
            trouble_(true);
        }
    }
}

} // namespace clicker::session
