// GET /metrics on its own address (serve --metrics-listen): Prometheus text
// with the server's counters; the participants' address does not serve it.
#include "server_process.hpp"

#include <gtest/gtest.h>

#include <regex>

using clicker::testing::http_get;
using clicker::testing::ServerProcess;
using clicker::testing::temp_dir;

namespace {

const std::string metrics_study = std::string(CLICKER_SOURCE_DIR) + "/tests/fixtures/one-block-study";

unsigned short metrics_port(const std::string& banner)
{
    std::smatch m;
    const std::regex line(R"(metrics: +http://127\.0\.0\.1:(\d+)/metrics)");
    return std::regex_search(banner, m, line) ? static_cast<unsigned short>(std::stoi(m[1].str())) : 0;
}

double sample(const std::string& text, const std::string& name)
{
    std::smatch m;
    const std::regex line("\n" + name + R"( ([0-9.e+-]+)\n)");
    return std::regex_search(text, m, line) ? std::stod(m[1].str()) : -1;
}

} // namespace

TEST(Metrics, ServedOnTheirOwnAddressInPrometheusText)
{
    const auto dir = temp_dir("metrics");
    ServerProcess server(dir / "db.sqlite", {"--study", metrics_study, "--metrics-listen", "127.0.0.1:0"});
    const unsigned short port = metrics_port(server.output().tail());
    ASSERT_NE(port, 0) << server.output().tail();
    ASSERT_NE(port, server.port());

    for (int i = 0; i < 3; ++i) {
        EXPECT_EQ(http_get(server.port(), "/healthz").result_int(), 200);
    }
    EXPECT_EQ(http_get(server.port(), "/metrics").result_int(), 404); // not on the public address
    const auto res = http_get(port, "/metrics");
    ASSERT_EQ(res.result_int(), 200);
    EXPECT_EQ(res[boost::beast::http::field::content_type], "text/plain; version=0.0.4; charset=utf-8");
    const std::string& text = res.body();
    EXPECT_GE(sample(text, "clicker_http_requests_total"), 4) << text; // three /healthz, one /metrics 404
    EXPECT_EQ(sample(text, "clicker_live_sessions"), 0) << text;
    EXPECT_EQ(sample(text, "clicker_writer_healthy"), 1) << text;
    EXPECT_EQ(sample(text, "clicker_writer_failed_jobs_total"), 0) << text;
    EXPECT_NE(text.find("# TYPE clicker_step_lateness_seconds histogram\n"), std::string::npos) << text;
    EXPECT_NE(text.find("clicker_step_lateness_seconds_bucket{le=\"+Inf\"} 0\n"), std::string::npos) << text;
    EXPECT_NE(text.find("# TYPE clicker_writer_commit_seconds histogram\n"), std::string::npos) << text;
    // Every sample line is `name{labels} value` or `name value`.
    const std::regex sample_line(R"([a-z_]+(\{[a-z_]+="[^"]*"(,[a-z_]+="[^"]*")*\})? [-+0-9.eInfNa]+)");
    std::size_t samples = 0;
    for (std::size_t at = 0; at < text.size();) {
        const auto end = text.find('\n', at);
        const std::string line = text.substr(at, end - at);
        at = end + 1;
        if (line.rfind("# HELP ", 0) == 0 || line.rfind("# TYPE ", 0) == 0) {
            continue;
        }
        EXPECT_TRUE(std::regex_match(line, sample_line)) << line;
        ++samples;
    }
    EXPECT_GT(samples, 20U);

    EXPECT_EQ(http_get(port, "/").result_int(), 404);
    EXPECT_EQ(clicker::testing::http_send(port, boost::beast::http::verb::post, "/metrics", "").result_int(), 405);
}

TEST(Metrics, OffByDefault)
{
    const auto dir = temp_dir("metrics-off");
    ServerProcess server(dir / "db.sqlite", {"--study", metrics_study});
    EXPECT_EQ(server.output().tail().find("metrics:"), std::string::npos) << server.output().tail();
    EXPECT_EQ(http_get(server.port(), "/metrics").result_int(), 404);
}
