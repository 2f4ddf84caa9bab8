#include "server/monitoring/server_metrics.hpp"

#include "server/monitoring/prometheus_text.hpp"
#include "server/net/health.hpp"
#include "server/net/server_context.hpp"
#include "server/session/session_host.hpp"
#include "server/storage/writer.hpp"

namespace clicker::monitoring {

Histogram step_lateness(const session::LatenessHistogram& lateness)
{
    const nlohmann::json j = lateness.to_json();
    Histogram h;
    for (const auto& bucket : j.at("buckets")) {
        if (!bucket.at("le_us").is_null()) {
            h.upper_bounds.push_back(bucket.at("le_us").get<double>() / 1e6);
        }
        h.counts.push_back(bucket.at("count").get<std::uint64_t>());
    }
    h.count = j.at("count").get<std::uint64_t>();
    h.sum = j.value("sum_us", 0.0) / 1e6;
    return h;
}

namespace {

Histogram commit_times(const storage::CommitLatency& latency)
{
    Histogram h;
    for (const auto bound : storage::CommitLatency::bounds_us) {
        h.upper_bounds.push_back(static_cast<double>(bound) / 1e6);
    }
    h.counts.assign(latency.counts.begin(), latency.counts.end());
    h.count = latency.count;
    h.sum = static_cast<double>(latency.sum_us) / 1e6;
    return h;
}

} // namespace

std::string server_metrics(const net::ServerContext& ctx)
{
    PrometheusText out;
    const auto& c = ctx.counters;
    out.gauge("clicker_build_info", "The clicker version and the study this server runs (always 1).", 1,
              "version=" + PrometheusText::quoted(CLICKER_VERSION) +
                  ",study=" + PrometheusText::quoted(ctx.study.name));
    out.gauge("clicker_uptime_seconds", "Seconds since this server started.",
              std::chrono::duration<double>(std::chrono::steady_clock::now() - ctx.started).count());
    out.counter("clicker_http_requests_total", "HTTP requests received (pages, API calls, files).",
                static_cast<double>(c.http_requests.load()));
    out.gauge("clicker_open_connections", "Open HTTP and WebSocket connections.",
              static_cast<double>(c.open_connections.load()));
    if (ctx.sessions) {
        const session::SessionHost& sessions = *ctx.sessions;
        out.gauge("clicker_live_sessions", "Training sessions in memory (running, paused, or waiting for a reconnect).",
                  static_cast<double>(sessions.live_sessions()));
        out.counter("clicker_training_sessions_started_total", "Training sessions started or resumed over a WebSocket.",
                    static_cast<double>(sessions.sessions_started()));
        out.gauge("clicker_rows_waiting", "Rows the sessions hold back because the database refused them.",
                  static_cast<double>(sessions.rows_waiting()));
        out.gauge("clicker_plans_cached", "Planning precomputations held in memory.",
                  static_cast<double>(ctx.sessions->plans().size()));
        out.histogram("clicker_step_lateness_seconds", "How late each step was sent after its absolute deadline.",
                      step_lateness(sessions.lateness()));
        const nlohmann::json late = sessions.lateness().to_json();
        const auto seconds = [&](const char* key) { return late.value(key, 0.0) / 1e6; };
        out.gauges("clicker_step_lateness_quantile_seconds",
                   "Step lateness quantiles since start, from fine log-linear buckets (each at most 6.25% above the "
                   "true value).",
                   {{"quantile=\"0.5\"", seconds("p50_us")},
                    {"quantile=\"0.9\"", seconds("p90_us")},
                    {"quantile=\"0.99\"", seconds("p99_us")},
                    {"quantile=\"0.999\"", seconds("p999_us")}});
        out.gauge("clicker_step_lateness_max_seconds", "The latest any step was sent since start.", seconds("max_us"));
    }
    out.counter("clicker_websocket_messages_rejected_total",
                "WebSocket messages refused (malformed, too large, over the rate limit).",
                static_cast<double>(c.messages_rejected.load()));
    if (ctx.writer != nullptr) {
        const auto s = ctx.writer->stats();
        out.gauge("clicker_writer_queue_jobs", "Writes waiting for the database writer.",
                  static_cast<double>(s.queued));
        out.gauge("clicker_writer_queue_jobs_max", "The most writes that have waited for the writer at once since start.",
                  static_cast<double>(s.queued_max));
        out.counter("clicker_writer_committed_jobs_total", "Writes committed to the database.",
                    static_cast<double>(s.committed_jobs));
        out.counter("clicker_writer_failed_jobs_total", "Writes that failed in the database (rolled back).",
                    static_cast<double>(s.failed_jobs));
        out.counter("clicker_writer_rejected_jobs_total", "Writes refused because the writer's queue was full.",
                    static_cast<double>(s.rejected_jobs));
        out.counter("clicker_writer_transactions_total", "Database transactions the writer committed or tried.",
                    static_cast<double>(s.transactions));
        out.histogram("clicker_writer_commit_seconds", "Time of one writer transaction, BEGIN to COMMIT.",
                      commit_times(s.commit_latency));
        out.gauge("clicker_writer_healthy", "1 while the database accepts writes and no rows wait (as /healthz), else 0.",
                  ctx.sessions && net::healthy(ctx) ? 1 : 0);
    }
    return out.text();
}

} // namespace clicker::monitoring
