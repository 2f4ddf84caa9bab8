// /metrics text: Prometheus' exposition format, histograms cumulative with
// +Inf equal to the count, and the server's counters under stable names.
#include "server/monitoring/prometheus_text.hpp"
#include "server/monitoring/server_metrics.hpp"
#include "server/net/server_context.hpp"
#include "server/session/lateness_histogram.hpp"
#include "server/session/scheduler.hpp"
#include "server/session/session_host.hpp"
#include "server/storage/writer.hpp"

#include "support/temp_dir.hpp"

#include <gtest/gtest.h>

#include <future>

using clicker::monitoring::Histogram;
using clicker::monitoring::PrometheusText;

TEST(PrometheusText, WritesHelpTypeAndSamples)
{
    PrometheusText out;
    out.counter("x_total", "Things.", 3);
    out.gauge("y", "Level.", 0.5, "a=" + PrometheusText::quoted("q\"\\\n"));
    EXPECT_EQ(out.text(), "# HELP x_total Things.\n# TYPE x_total counter\nx_total 3\n"
                          "# HELP y Level.\n# TYPE y gauge\ny{a=\"q\\\"\\\\\\n\"} 0.5\n");
}

TEST(PrometheusText, HistogramBucketsAreCumulativeAndEndWithInfEqualToTheCount)
{
    PrometheusText out;
    Histogram h;
    h.upper_bounds = {0.0001, 0.00025, 0.05};
    h.counts = {2, 0, 3, 1};
    h.count = 6;
    h.sum = 0.125;
    out.histogram("lateness_seconds", "Late.", h);
    EXPECT_EQ(out.text(), "# HELP lateness_seconds Late.\n# TYPE lateness_seconds histogram\n"
                          "lateness_seconds_bucket{le=\"0.0001\"} 2\n"
                          "lateness_seconds_bucket{le=\"0.00025\"} 2\n"
                          "lateness_seconds_bucket{le=\"0.05\"} 5\n"
                          "lateness_seconds_bucket{le=\"+Inf\"} 6\n"
                          "lateness_seconds_sum 0.125\n"
                          "lateness_seconds_count 6\n");
}

TEST(ServerMetrics, ReportsTheCountersTheSessionsAndTheWriter)
{
    const auto dir = clicker::testing::fresh_temp_dir("metrics");
    clicker::storage::Writer writer(dir / "m.sqlite", 100);
    std::promise<void> done;
    ASSERT_TRUE(writer.submit({[](SQLite::Database&) {}, [&](bool, const std::string&) { done.set_value(); }}));
    done.get_future().wait();

    clicker::net::ServerContext ctx;
    ctx.study.name = "need-for-speed";
    ctx.writer = &writer;
    ctx.counters.http_requests = 7;
    ctx.counters.open_connections = 2;
    // No session ever opens here: the factory is never called.
    ctx.sessions = std::make_unique<clicker::session::SessionHost>(
        clicker::session::SessionHost::Services{&writer, nullptr, &ctx.study.resources, nullptr},
        [] { return std::shared_ptr<clicker::session::Scheduler>(); });
    const std::string text = clicker::monitoring::server_metrics(ctx);
    for (const std::string line :
         {"clicker_build_info{version=\"" CLICKER_VERSION "\",study=\"need-for-speed\"} 1\n",
          "clicker_http_requests_total 7\n", "clicker_open_connections 2\n", "clicker_live_sessions 0\n",
          "clicker_training_sessions_started_total 0\n", "clicker_rows_waiting 0\n",
          "clicker_step_lateness_seconds_bucket{le=\"+Inf\"} 0\n", "clicker_step_lateness_seconds_count 0\n",
          "clicker_step_lateness_quantile_seconds{quantile=\"0.99\"} 0\n",
          "clicker_step_lateness_quantile_seconds{quantile=\"0.999\"} 0\n", "clicker_step_lateness_max_seconds 0\n",
          "clicker_writer_committed_jobs_total 1\n", "clicker_writer_failed_jobs_total 0\n",
          "clicker_writer_queue_jobs 0\n", "clicker_writer_commit_seconds_count 1\n", "clicker_writer_healthy 1\n"}) {
        EXPECT_NE(text.find(line), std::string::npos) << line << "in:\n" << text;
    }
    // Every bucket the session's histogram has, plus +Inf.
    std::size_t buckets = 0;
    for (std::size_t at = 0; (at = text.find("clicker_step_lateness_seconds_bucket{", at)) != std::string::npos; ++at) {
        ++buckets;
    }
    EXPECT_EQ(buckets, clicker::session::LatenessHistogram::bounds_us.size() + 1);
}

TEST(ServerMetrics, StepLatenessInSecondsWithTheSessionsBuckets)
{
    clicker::session::LatenessHistogram lateness;
    lateness.add(50);     // first bucket
    lateness.add(3000);   // 5 ms bucket
    lateness.add(900000); // open bucket
    PrometheusText out;
    out.histogram("clicker_step_lateness_seconds", "Late.", clicker::monitoring::step_lateness(lateness));
    const std::string text = out.text();
    for (const std::string line :
         {"clicker_step_lateness_seconds_bucket{le=\"0.0001\"} 1\n",
          "clicker_step_lateness_seconds_bucket{le=\"0.005\"} 2\n",
          "clicker_step_lateness_seconds_bucket{le=\"+Inf\"} 3\n", "clicker_step_lateness_seconds_sum 0.90305\n",
          "clicker_step_lateness_seconds_count 3\n"}) {
        EXPECT_NE(text.find(line), std::string::npos) << line << "in:\n" << text;
    }
}
