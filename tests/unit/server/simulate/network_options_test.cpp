// The pieces of `clicker simulate --connect` that need no server: the
// ws://HOST:PORT address and the load numbers' percentiles.
#include "server/session/lateness_histogram.hpp"
#include "server/simulate/load_stats.hpp"
#include "server/simulate/network_simulation.hpp"

#include <gtest/gtest.h>

using namespace clicker::simulate;

TEST(ConnectUrl, TakesHostAndPort)
{
    const auto a = parse_connect_url("ws://127.0.0.1:8080");
    ASSERT_TRUE(a);
    EXPECT_EQ(a->host, "127.0.0.1");
    EXPECT_EQ(a->port, "8080");
    const auto b = parse_connect_url("ws://localhost:9/");
    ASSERT_TRUE(b);
    EXPECT_EQ(b->host, "localhost");
    EXPECT_EQ(b->port, "9");
    const auto c = parse_connect_url("ws://[::1]:8080");
    ASSERT_TRUE(c);
    EXPECT_EQ(c->host, "::1");
}

TEST(ConnectUrl, RefusesAnythingElse)
{
    for (const char* bad : {"", "127.0.0.1:8080", "http://127.0.0.1:8080", "wss://example.org:443", "ws://host",
                            "ws://:8080", "ws://host:0", "ws://host:65536", "ws://host:80x", "ws://host:80/ws",
                            "ws://user@host:80", "ws://::1:80"}) {
        EXPECT_FALSE(parse_connect_url(bad)) << bad;
    }
}

TEST(LoadPercentiles, NearestRank)
{
    std::vector<double> v;
    for (int i = 100; i >= 1; --i) {
        v.push_back(i);
    }
    const auto p = percentiles_of(v);
    EXPECT_EQ(p.count, 100U);
    EXPECT_DOUBLE_EQ(p.p50, 50.0);
    EXPECT_DOUBLE_EQ(p.p95, 95.0);
    EXPECT_DOUBLE_EQ(p.p99, 99.0);
    EXPECT_DOUBLE_EQ(p.max, 100.0);
    std::vector<double> one{7.0};
    EXPECT_DOUBLE_EQ(percentiles_of(one).p99, 7.0);
    std::vector<double> none;
    EXPECT_EQ(percentiles_of(none).count, 0U);
}

TEST(LoadStats, StepLatenessIsMeasuredFromEachBlocksMostPunctualStep)
{
    LoadStats stats;
    // Offsets (arrival - k * T): on time, 3 ms late, on time, 10 ms late.
    stats.add_block_steps({1000.0, 1003.0, 1000.0, 1010.0});
    // Another block with its own origin.
    stats.add_block_steps({5.0, 6.0});
    stats.add_failure("http connect");
    stats.add_failure("http connect");
    const auto r = stats.report();
    EXPECT_EQ(r.step_lateness_ms.count, 6U);
    EXPECT_DOUBLE_EQ(r.step_lateness_ms.max, 10.0);
    EXPECT_DOUBLE_EQ(r.step_lateness_ms.p50, 0.0);
    EXPECT_EQ(r.failures.at("http connect"), 2);
}

// The load generator's server lateness is the run's: the fine histogram
// after the run less the one before, read with the histogram's own rule.
TEST(NetworkSimulation, ServerLatenessIsTheDifferenceOfTheFineHistograms)
{
    clicker::session::LatenessHistogram before_run;
    for (int i = 0; i < 1000; ++i) {
        before_run.add(30000); // 30 ms: late steps before the run, not of it
    }
    const nlohmann::json before = {{"training", {{"step_lateness", before_run.to_json()}}}};
    clicker::session::LatenessHistogram during;
    for (int i = 0; i < 1000; ++i) {
        during.add(30000);
    }
    for (std::int64_t i = 1; i <= 1000; ++i) {
        during.add(i); // the run: 1 us ... 1 ms
    }
    const nlohmann::json after = {{"training", {{"step_lateness", during.to_json()}}}};
    const auto s = clicker::simulate::lateness_between(before, after);
    EXPECT_EQ(s.steps, 1000);
    EXPECT_GE(s.p50_us, 500);
    EXPECT_LE(s.p50_us, 532);
    EXPECT_GE(s.p99_us, 990);
    EXPECT_LE(s.p99_us, 1052);
    EXPECT_EQ(s.max_us, 30000); // since the server started
    // A report without fine buckets (an older server) gives no steps, not a wrong figure.
    EXPECT_EQ(clicker::simulate::lateness_between(before, nlohmann::json::object()).steps, 0);
}
