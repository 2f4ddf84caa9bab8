#include "server/http/cookies.hpp"

#include <gtest/gtest.h>

using clicker::web::cookie_value;
using clicker::web::participant_set_cookie;

TEST(Cookies, FindsTheNamedCookieAmongOthers)
{
    EXPECT_EQ(cookie_value("a=1; clicker_participant=tok123; b=2", "clicker_participant"), "tok123");
    EXPECT_EQ(cookie_value("clicker_participant=x", "clicker_participant"), "x");
    EXPECT_EQ(cookie_value("  a=1 ;clicker_participant = y ;", "clicker_participant"), "y");
}

TEST(Cookies, NamesMatchExactly)
{
    EXPECT_FALSE(cookie_value("xclicker_participant=1; clicker_participantx=2", "clicker_participant"));
    EXPECT_EQ(cookie_value("xclicker_participant=1; clicker_participant=3", "clicker_participant"), "3");
}

TEST(Cookies, TheFirstMatchWins)
{
    EXPECT_EQ(cookie_value("c=first; c=second", "c"), "first");
}

TEST(Cookies, QuotesAreStrippedAndBadValuesRefused)
{
    EXPECT_EQ(cookie_value("c=\"abc\"", "c"), "abc");
    EXPECT_FALSE(cookie_value("c=a\\b", "c"));
    EXPECT_FALSE(cookie_value("c=\"a", "c"));
    EXPECT_EQ(cookie_value("c=", "c"), "");
}

TEST(Cookies, EmptyAndMalformedHeadersGiveNothing)
{
    EXPECT_FALSE(cookie_value("", "c"));
    EXPECT_FALSE(cookie_value(";;;", "c"));
    EXPECT_FALSE(cookie_value("novalue; other", "c"));
    EXPECT_FALSE(cookie_value("c=1", ""));
    EXPECT_EQ(cookie_value("junk; c=ok", "c"), "ok");
}

TEST(Cookies, SetCookieCarriesTheAttributes)
{
    EXPECT_EQ(participant_set_cookie("t", false), "clicker_participant=t; Path=/; HttpOnly; SameSite=Lax");
    EXPECT_EQ(participant_set_cookie("t", true), "clicker_participant=t; Path=/; HttpOnly; SameSite=Lax; Secure");
}
