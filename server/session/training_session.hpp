#pragma once
// One participant's training block: the agent steps on absolute deadlines,
// each step is sent to the page and stored, and each feedback press is stored
// and acknowledged only after its transaction committed. Runs entirely on
// its connection's strand; owns itself through shared_from_this.

#include "learner/cleanup/cleanup_world.hpp"
#include "server/net/beast.hpp"
#include "server/protocol/client_message.hpp"
#include "server/session/clock.hpp"

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

namespace SQLite {
class Database;
}

namespace clicker::net {
struct ServerContext;
class Outbox;
} // namespace clicker::net

namespace clicker::session {

class TrainingSession : public std::enable_shared_from_this<TrainingSession> {
public:
    TrainingSession(net::asio::any_io_executor strand, net::ServerContext& context, std::weak_ptr<net::Outbox> outbox,
                    ClockSource clock);

    // Stores the session row, sends the welcome, starts stepping.
    void start();
    // Stops stepping; pending writes still complete.
    void stop();

    void on_feedback(const protocol::FeedbackMessage& message, std::int64_t received_us);

    // Now on this session's time line.
    [[nodiscard]] std::int64_t now_us() const { return timeline_.to_us(clock_.steady_now()); }
    [[nodiscard]] const std::string& id() const { return id_; }

private:
    void schedule_next();
    void on_deadline(net::error_code ec);
    void take_step();
    void send(std::string message);
    // Queues a write; on commit (or failure) `then` runs on this strand.
    void store(std::function<void(SQLite::Database&)> apply, std::function<void(bool ok)> then);

    net::asio::any_io_executor strand_;
    net::ServerContext& context_;
    std::weak_ptr<net::Outbox> outbox_;
    ClockSource clock_;
    TimeLine timeline_;
    net::asio::steady_timer timer_;
    std::string id_;
    std::uint64_t seed_;

    learner::cleanup::CleanupWorld world_;
    learner::cleanup::Positions positions_;
    std::int64_t step_index_ = -1; // the last step sent; -1 before the first
    SteadyTime next_deadline_{};
    bool stopped_ = false;
};

} // namespace clicker::session
