#pragma once
// A training session's writes, in the order the session made them and never
// dropped. In clicker serve (Mode::ordered) one job is in flight at a time;
// rows the session adds meanwhile go together in the next job (one write
// job per step, whatever the step wrote). A job that fails (a full disk, a
// write lock held by another process, a read-only file) or that the writer's
// full queue refuses is tried again after a growing delay, with everything
// behind it, so the database always holds a prefix of the session's rows and
// a rebuild after a restart replays exactly. While it retries, the session
// pauses its block (reason "saving") and /healthz reports degraded
// (`waiting` counts the rows held back, for the whole process).
//
// clicker simulate's writer is one long transaction that cannot lose a row
// without failing the run; there (Mode::direct) each row goes to the writer
// at once, and only rows something waits for hold virtual time, so the
// simulation runs ahead of the writer.

#include "server/session/scheduler.hpp"

#include <atomic>
#include <chrono>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <string>

namespace SQLite {
class Database;
}
namespace clicker::storage {
class Writer;
}

namespace clicker::session {

class SessionStore : public std::enable_shared_from_this<SessionStore> {
public:
    enum class Mode { ordered, direct };
    using Apply = std::function<void(SQLite::Database&)>;
    // Runs on the scheduler once the row is stored: ok = true. In direct mode
    // a failed write calls it with ok = false; in ordered mode it never does.
    using Stored = std::function<void(bool ok)>;
    // Runs on the scheduler when the store starts retrying (true) and when
    // everything held back is stored again (false).
    using Trouble = std::function<void(bool failing)>;

    // `waiting` (may be null) counts the rows held back for a retry.
    SessionStore(storage::Writer* writer, std::shared_ptr<Scheduler> scheduler, Mode mode, std::string label,
                 std::atomic<std::int64_t>* waiting);
    ~SessionStore();
    SessionStore(const SessionStore&) = delete;
    SessionStore& operator=(const SessionStore&) = delete;

    void on_trouble(Trouble trouble) { trouble_ = std::move(trouble); }
    // Only on the scheduler's thread.
    void add(Apply apply, Stored stored = {});
    [[nodiscard]] bool failing() const { return failing_; }
    // The participant withdrew: rows not handed to the writer are dropped,
    // later ones are refused, no retry follows, and `then` runs on the
    // scheduler. A job the writer already holds runs before any job queued
    // from `then` (the writer keeps submission order), so a delete queued
    // there removes everything this session stored.
    void abandon(std::function<void()> then);
    [[nodiscard]] Mode mode() const { return mode_; }

    // The first retry waits this long; each next one twice as long, up to max_retry_delay.
    static constexpr std::chrono::milliseconds first_retry_delay{250};
    static constexpr std::chrono::milliseconds max_retry_delay{8000};

private:
    struct Row {
        std::shared_ptr<const Apply> apply; // shared with the writer's job while it is in flight
        Stored stored;
    };
    void send_direct(Row row);
    void flush();
    void on_done(bool ok, const std::string& error);
    void retry_later(const std::string& why);

    storage::Writer* writer_;
    std::shared_ptr<Scheduler> scheduler_;
    Mode mode_;
    std::string label_;
    std::atomic<std::int64_t>* waiting_;
    Trouble trouble_;
    std::deque<Row> queued_;   // not yet handed to the writer
    std::deque<Row> in_flight_; // the job the writer holds
    bool failing_ = false;
    std::int64_t held_back_ = 0; // rows counted in *waiting_
    int failures_ = 0;           // in a row
    std::unique_ptr<Timer> retry_timer_;
    bool abandoned_ = false;
};

} // namespace clicker::session
