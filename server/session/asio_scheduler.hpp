#pragma once
// The real clock: a strand of the server's io_context and steady_timers with
// absolute deadlines (epoll arms a timerfd on CLOCK_MONOTONIC).

#include "server/net/beast.hpp"
#include "server/session/scheduler.hpp"

namespace clicker::session {

class AsioScheduler final : public Scheduler {
public:
    explicit AsioScheduler(net::asio::any_io_executor executor);
    [[nodiscard]] SteadyTime now() const override;
    [[nodiscard]] std::int64_t wall_now_us() const override;
    void post(std::function<void()> fn) override;
    [[nodiscard]] std::unique_ptr<Timer> make_timer() override;
    [[nodiscard]] const net::asio::strand<net::asio::any_io_executor>& strand() const { return strand_; }

private:
    net::asio::strand<net::asio::any_io_executor> strand_;
};

} // namespace clicker::session
