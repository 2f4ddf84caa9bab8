#pragma once
// The one home of live training sessions. `clicker serve` (on a WebSocket
// upgrade) and `clicker simulate` (its in-process page) both open a
// participant's block here, so every session is built the same way: the same
// services, one registry (a reconnect within the grace period finds its
// session), one plan cache and one step-lateness histogram.

#include "server/flow/training_gateway.hpp"
#include "server/session/lateness_histogram.hpp"
#include "server/session/session_registry.hpp"
#include "server/session/session_store.hpp"
#include "server/training/plan_cache.hpp"

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>

namespace clicker::auth {
class IdSource;
}
namespace clicker::storage {
class Writer;
}
namespace clicker::study {
struct StudyResources;
}

namespace clicker::session {

class Peer;
class Scheduler;
class TrainingSession;

class SessionHost {
public:
    struct Services {
        storage::Writer* writer = nullptr;
        flow::TrainingGateway* gateway = nullptr; // null: no study engine (tests)
        const study::StudyResources* resources = nullptr;
        auth::IdSource* ids = nullptr;            // null: the system's random source
        // clicker serve: ordered, retried writes; clicker simulate: straight to the writer.
        SessionStore::Mode write_mode = SessionStore::Mode::ordered;
    };
    // Where a new session runs: its own strand of the server's io_context, or
    // the simulation's one virtual-time scheduler.
    using SchedulerFactory = std::function<std::shared_ptr<Scheduler>()>;

    SessionHost(Services services, SchedulerFactory schedulers, std::size_t planning_threads = 1);
    SessionHost(const SessionHost&) = delete;
    SessionHost& operator=(const SessionHost&) = delete;

    // The live session of this participant's block, or a new one, started;
    // `peer` is attached to it either way. Thread-safe.
    std::shared_ptr<TrainingSession> open(const flow::TrainingAssignment& assignment, std::shared_ptr<Peer> peer);

    // The participant withdrew: each of their live sessions stops and drops
    // what it has not stored (TrainingSession::withdraw); `then` runs once all
    // have (at once when there is none), on a session's thread.
    void withdraw(const std::string& participant_id, std::function<void()> then);

    [[nodiscard]] std::size_t live_sessions() const { return registry_.size(); }
    [[nodiscard]] std::int64_t sessions_started() const { return started_.load(); }
    [[nodiscard]] training::PlanCache& plans() { return plans_; }
    [[nodiscard]] const LatenessHistogram& lateness() const { return lateness_; }
    // Rows the sessions hold back because the database refused them; /healthz
    // is degraded until they are stored.
    [[nodiscard]] std::int64_t rows_waiting() const { return rows_waiting_.load(); }

private:
    Services services_;
    SchedulerFactory schedulers_;
    SessionRegistry registry_;
    training::PlanCache plans_;
    LatenessHistogram lateness_;
    std::atomic<std::int64_t> started_{0};
    std::atomic<std::int64_t> rows_waiting_{0};
};

} // namespace clicker::session
