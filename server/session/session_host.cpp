#include "server/session/session_host.hpp"

#include "server/session/peer.hpp"
#include "server/session/scheduler.hpp"
#include "server/session/training_session.hpp"

namespace clicker::session {

SessionHost::SessionHost(Services services, SchedulerFactory schedulers, std::size_t planning_threads)
    : services_(services), schedulers_(std::move(schedulers)), plans_(planning_threads)
{
}

std::shared_ptr<TrainingSession> SessionHost::open(const flow::TrainingAssignment& assignment,
                                                   std::shared_ptr<Peer> peer)
{
    bool created = false;
    auto session = registry_.find_or_create(TrainingSession::key_of(assignment), [&] {
        created = true;
        SessionServices services{services_.writer, services_.gateway, &plans_,    services_.resources,
                                 &registry_,       &lateness_,        services_.ids};
        services.write_mode = services_.write_mode;
        services.rows_waiting = &rows_waiting_;
        return std::make_shared<TrainingSession>(services, assignment, schedulers_());
    });
    if (created) {
        ++started_;
        session->start();
    }
    session->attach(std::move(peer));
    return session;
}

void SessionHost::withdraw(const std::string& participant_id, std::function<void()> then)
{
    const auto sessions = registry_.of_participant(participant_id);
    if (sessions.empty()) {
        then();
        return;
    }
    auto left = std::make_shared<std::atomic<std::size_t>>(sessions.size());
    auto shared_then = std::make_shared<std::function<void()>>(std::move(then));
    for (const auto& s : sessions) {
        s->withdraw([left, shared_then] {
            if (left->fetch_sub(1) == 1) {
                (*shared_then)();
            }
        });
    }
}

} // namespace clicker::session
