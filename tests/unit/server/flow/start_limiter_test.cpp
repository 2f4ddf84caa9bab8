// New participants per address: a burst, then one per refill period; other
// addresses are untouched; the table of addresses stays bounded.
#include "server/flow/start_limiter.hpp"

#include <gtest/gtest.h>

using clicker::flow::StartLimiter;
using clicker::flow::StartLimits;

TEST(StartLimiter, ABurstThenOnePerRefillPeriod)
{
    StartLimiter limiter(StartLimits{3, 1'000'000, 100});
    std::int64_t now = 5'000'000;
    int allowed = 0;
    for (int i = 0; i < 10; ++i) {
        allowed += limiter.take("10.0.0.1", now) ? 1 : 0;
    }
    EXPECT_EQ(allowed, 3);
    EXPECT_FALSE(limiter.take("10.0.0.1", now + 999'999));
    EXPECT_TRUE(limiter.take("10.0.0.1", now + 1'000'000));
    EXPECT_FALSE(limiter.take("10.0.0.1", now + 1'000'001));
    // Another address starts normally meanwhile.
    EXPECT_TRUE(limiter.take("10.0.0.2", now + 1'000'001));
    // A long pause refills to the burst, never beyond it.
    now += 3'600'000'000;
    allowed = 0;
    for (int i = 0; i < 10; ++i) {
        allowed += limiter.take("10.0.0.1", now) ? 1 : 0;
    }
    EXPECT_EQ(allowed, 3);
}

TEST(StartLimiter, KeepsAtMostTheConfiguredNumberOfAddresses)
{
    StartLimiter limiter(StartLimits{2, 1'000'000, 10});
    for (int i = 0; i < 10; ++i) {
        EXPECT_TRUE(limiter.take("a" + std::to_string(i), 0));
    }
    // Full, and every bucket still holds information: a new address is refused.
    EXPECT_FALSE(limiter.take("new", 0));
    EXPECT_EQ(limiter.addresses(), 10U);
    // Once they have refilled, their buckets are dropped to make room.
    EXPECT_TRUE(limiter.take("new", 2'000'000));
    EXPECT_LE(limiter.addresses(), 10U);
}

TEST(StartLimiter, AnUnknownAddressIsNotCounted)
{
    StartLimiter limiter(StartLimits{1, 1'000'000, 10});
    for (int i = 0; i < 100; ++i) {
        EXPECT_TRUE(limiter.take("", 0));
    }
    EXPECT_EQ(limiter.addresses(), 0U);
}
