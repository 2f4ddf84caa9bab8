// What keeps a sign-in flood cheap: refused attempts counted in memory with
// one summary per window, and the password checks' own small queue with one
// place per client address.
#include "server/auth/hash_queue.hpp"
#include "server/auth/sign_in_refusals.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <future>
#include <thread>

using namespace clicker::auth;
using namespace std::chrono_literals;

TEST(SignInRefusals, AWindowOfRefusalsIsOneSummary)
{
    SignInRefusals refusals(60'000'000);
    EXPECT_FALSE(refusals.take(0, true));
    for (int i = 0; i < 1000; ++i) {
        refusals.record("alice", i % 10 == 0 ? "192.0.2.2" : "192.0.2.1", 1'000'000 + i);
    }
    refusals.record("bob", "192.0.2.3", 2'000'000);
    EXPECT_FALSE(refusals.take(30'000'000)) << "the window is still open";
    const auto s = refusals.take(61'000'001);
    ASSERT_TRUE(s);
    EXPECT_EQ(s->refused, 1001);
    EXPECT_EQ(s->addresses, 3u);
    EXPECT_EQ(s->names, 2u);
    EXPECT_EQ(s->top_address, "192.0.2.1");
    EXPECT_EQ(s->top_address_refused, 900);
    EXPECT_EQ(s->window_start_us, 1'000'000);
    EXPECT_FALSE(refusals.take(62'000'000, true)) << "taken: a new window starts empty";
}

TEST(SignInRefusals, MemoryStaysBoundedUnderDistinctAddresses)
{
    SignInRefusals refusals;
    for (std::size_t i = 0; i < SignInRefusals::max_keys + 500; ++i) {
        refusals.record("n" + std::to_string(i), "a" + std::to_string(i), 1);
    }
    const auto s = refusals.take(2, true);
    ASSERT_TRUE(s);
    EXPECT_EQ(s->refused, static_cast<std::int64_t>(SignInRefusals::max_keys + 500));
    EXPECT_EQ(s->addresses, SignInRefusals::max_keys);
}

TEST(HashQueue, OnePlacePerAddressAndABoundOnAll)
{
    HashQueue queue(3);
    queue.start();
    std::promise<void> release;
    auto released = release.get_future().share();
    std::atomic<int> ran{0};
    const auto blocking = [&] {
        released.wait();
        ++ran;
    };
    // The first check takes the thread.
    std::promise<void> started;
    EXPECT_TRUE(queue.submit("192.0.2.1", [&] {
        started.set_value();
        blocking();
    }));
    started.get_future().wait();
    // One more may wait for the same address, never two.
    EXPECT_TRUE(queue.submit("192.0.2.1", blocking));
    EXPECT_FALSE(queue.submit("192.0.2.1", blocking)) << "one waiting check per address";
    // Others fill the queue (three waiting); then it refuses at once.
    EXPECT_TRUE(queue.submit("192.0.2.2", blocking));
    EXPECT_TRUE(queue.submit("192.0.2.3", blocking));
    EXPECT_FALSE(queue.submit("192.0.2.4", blocking)) << "a full queue refuses at once";
    release.set_value();
    for (int i = 0; i < 500 && ran < 4; ++i) {
        std::this_thread::sleep_for(10ms);
    }
    EXPECT_EQ(ran.load(), 4);
    // Started checks free their address.
    std::promise<void> done;
    EXPECT_TRUE(queue.submit("192.0.2.1", [&] { done.set_value(); }));
    EXPECT_EQ(done.get_future().wait_for(5s), std::future_status::ready);
    queue.stop();
    EXPECT_FALSE(queue.submit("192.0.2.9", [] {}));
}

TEST(HashQueue, TheTickRunsWhileIdle)
{
    HashQueue queue(2);
    std::atomic<int> ticks{0};
    queue.start([&] { ++ticks; }, 10ms);
    for (int i = 0; i < 300 && ticks < 3; ++i) {
        std::this_thread::sleep_for(10ms);
    }
    queue.stop();
    EXPECT_GE(ticks.load(), 3);
}
