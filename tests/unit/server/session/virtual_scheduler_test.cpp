#include "server/session/virtual_scheduler.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <string>

using namespace clicker::session;

// clicker simulate runs the writer's queued jobs as the scheduler's idle
// work: it must run before time moves on, so that a held write never lets a
// later timer fire first, and it must be called again while it finds work.
TEST(VirtualScheduler, IdleWorkRunsBeforeTimeMovesOn)
{
    VirtualScheduler s;
    std::string order;
    int pending = 0;
    s.set_idle_work([&] {
        if (pending == 0) {
            return false;
        }
        --pending;
        order += 'w';
        s.release();
        return true;
    });
    auto timer = s.make_timer();
    const auto t0 = s.now();
    s.post([&] {
        order += 'p';
        s.hold(); // two writes in flight
        s.hold();
        pending = 2;
    });
    timer->wait_until(t0 + std::chrono::seconds(1), [&] { order += 't'; });
    s.run();
    EXPECT_EQ(order, "pwwt");
    EXPECT_EQ(s.now(), t0 + std::chrono::seconds(1));
}
