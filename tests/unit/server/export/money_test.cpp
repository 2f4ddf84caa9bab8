#include "server/export/money.hpp"

#include <gtest/gtest.h>

using namespace clicker::exporting;

TEST(Money, DecimalAmountsBecomeWholeCents)
{
    EXPECT_EQ(parse_cents("1.50"), 150);
    EXPECT_EQ(parse_cents("1.5"), 150);
    EXPECT_EQ(parse_cents("2"), 200);
    EXPECT_EQ(parse_cents("0.05"), 5);
    EXPECT_EQ(parse_cents("0"), 0);
    EXPECT_FALSE(parse_cents(""));
    EXPECT_FALSE(parse_cents("1."));
    EXPECT_FALSE(parse_cents(".5"));
    EXPECT_FALSE(parse_cents("1.005"));
    EXPECT_FALSE(parse_cents("-1"));
    EXPECT_FALSE(parse_cents("1,50"));
    EXPECT_EQ(format_cents(150), "1.50");
    EXPECT_EQ(format_cents(5), "0.05");
    EXPECT_EQ(format_cents(175), "1.75");
    EXPECT_EQ(format_cents(1000), "10.00");
}
