#pragma once
// The real clock: a strand of the server's io_context and steady_timers with
// absolute deadlines (epoll arms a timerfd on CLOCK_MONOTONIC).

#include "server/session/scheduler.hpp"

#include <boost/asio/any_io_executor.hpp>
#include <boost/asio/strand.hpp>

namespace clicker::session {

class AsioScheduler final : public Scheduler {
public:
    explicit AsioScheduler(boost::asio::any_io_executor executor);
    [[nodiscard]] SteadyTime now() const override;
    [[nodiscard]] std::int64_t wall_now_us() const override;
    void post(std::function<void()> fn) override;
    [[nodiscard]] std::unique_ptr<Timer> make_timer() override;
    [[nodiscard]] const boost::asio::strand<boost::asio::any_io_executor>& strand() const { return strand_; }

private:
    boost::asio::strand<boost::asio::any_io_executor> strand_;
};

} // namespace clicker::session
