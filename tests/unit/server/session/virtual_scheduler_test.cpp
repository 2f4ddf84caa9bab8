#include "server/session/virtual_scheduler.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <string>
#include <thread>
#include <vector>

using namespace clicker::session;

// Work on other threads (writes, plans) comes back under holds: time never
// passes a hold, and the continuations run in the order the holds were
// taken, whichever thread finished first.
TEST(VirtualScheduler, HeldWorkRunsInHoldOrderBeforeTimeMovesOn)
{
    VirtualScheduler s;
    std::string order;
    std::vector<std::thread> workers;
    auto timer = s.make_timer();
    const auto t0 = s.now();
    s.post([&] {
        order += 'p';
        const auto first = s.hold();
        const auto second = s.hold();
        // The second finishes first.
        workers.emplace_back([&s, second, first, &order] {
            s.post_held(second, [&order] { order += '2'; });
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
            s.post_held(first, [&order] { order += '1'; });
        });
    });
    timer->wait_until(t0 + std::chrono::seconds(1), [&] { order += 't'; });
    s.run();
    for (auto& w : workers) {
        w.join();
    }
    EXPECT_EQ(order, "p12t");
    EXPECT_EQ(s.now(), t0 + std::chrono::seconds(1));
}

// run() returns only after the drain: a simulation's rows nobody waits for
// are written by then.
TEST(VirtualScheduler, RunDrainsBeforeItReturns)
{
    VirtualScheduler s;
    std::string order;
    s.set_drain([&] { order += 'd'; });
    s.post([&] { order += 'p'; });
    s.run();
    EXPECT_EQ(order, "pd");
}
