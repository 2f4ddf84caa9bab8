// The pieces that keep one client from taking the server: the connection
// cap derived from the open-file limit, one WebSocket rate per participant
// (a reconnect does not refill it, and reconnecting faster than the page's
// back-off is refused), and the throttle on floodable log lines.
#include "server/net/limits.hpp"
#include "server/logging/log_throttle.hpp"
#include "server/net/open_files.hpp"
#include "server/net/participant_rates.hpp"

#include <gtest/gtest.h>

using namespace clicker::net;
using namespace std::chrono_literals;

TEST(OpenFiles, TheConnectionCapLeavesDescriptorsForTheRest)
{
    EXPECT_EQ(connections_for(1024), 1024u - 128u);
    EXPECT_EQ(connections_for(256), 256u - 64u);
    EXPECT_EQ(connections_for(65536), 65536u - 8192u);
    EXPECT_EQ(connections_for(50), limits::min_connections);
    const DescriptorBudget budget = raise_open_file_limit();
    EXPECT_GE(budget.open_files, budget.soft_before);
    EXPECT_EQ(budget.max_connections, connections_for(budget.open_files));
}

TEST(ParticipantRates, ConnectionsOfOneParticipantShareOneMessageBucket)
{
    ParticipantRates rates;
    const auto t0 = ParticipantRates::Clock::now();
    auto first = rates.attach("p1", t0);
    ASSERT_TRUE(first);
    int taken = 0;
    while (first->take_message(t0)) {
        ++taken;
    }
    EXPECT_EQ(taken, static_cast<int>(limits::ws_message_burst));
    // A reconnect gets the same, empty, bucket.
    auto second = rates.attach("p1", t0 + 1ms);
    ASSERT_TRUE(second);
    EXPECT_FALSE(second->take_message(t0 + 1ms));
    // It refills at the sustained rate: 20 a second.
    EXPECT_TRUE(second->take_message(t0 + 100ms));
    // Another participant has their own.
    EXPECT_TRUE(rates.attach("p2", t0)->take_message(t0));
}

TEST(ParticipantRates, ReconnectingFasterThanThePagesBackOffIsRefused)
{
    ParticipantRates rates;
    const auto t0 = ParticipantRates::Clock::now();
    int admitted = 0;
    for (int i = 0; i < 10; ++i) {
        admitted += rates.attach("p1", t0 + std::chrono::milliseconds(i)) != nullptr;
    }
    EXPECT_EQ(admitted, static_cast<int>(limits::ws_attach_burst));
    // The page's own pace: its first reconnect delay is 250 ms.
    auto t = t0 + 10ms;
    for (int i = 0; i < 20; ++i) {
        t += 250ms;
        EXPECT_TRUE(rates.attach("p1", t)) << "reconnect " << i;
    }
}

TEST(ParticipantRates, IdleParticipantsAreForgotten)
{
    ParticipantRates rates;
    const auto t0 = ParticipantRates::Clock::now();
    for (int i = 0; i < 300; ++i) {
        (void)rates.attach("p" + std::to_string(i), t0);
    }
    const auto held = rates.attach("held", t0);
    // Minutes later the others' buckets are full again: the next sweep drops them.
    for (int i = 0; i < 300; ++i) {
        (void)rates.attach("q" + std::to_string(i), t0 + 10min);
    }
    EXPECT_LT(rates.size(), 320u);
    EXPECT_TRUE(held);
}

TEST(LogThrottle, AFloodBecomesAFewLinesAndACount)
{
    clicker::logging::LogThrottle throttle(3, 10s);
    const auto t0 = clicker::logging::LogThrottle::Clock::now();
    for (int i = 0; i < 1000; ++i) {
        throttle.log(spdlog::level::debug, "refused", t0 + std::chrono::milliseconds(i));
    }
    EXPECT_EQ(throttle.suppressed_total(), 997);
    throttle.log(spdlog::level::debug, "refused", t0 + 11s);
    EXPECT_EQ(throttle.suppressed_total(), 997);
}
