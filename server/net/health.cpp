#include "server/net/health.hpp"

#include "server/http/responses.hpp"
#include "server/net/server_context.hpp"
#include "server/storage/writer.hpp"

#include <chrono>

namespace clicker::net {

bool healthy(const ServerContext& ctx) { return ctx.writer->healthy() && ctx.sessions->rows_waiting() == 0; }

nlohmann::json health_report(const ServerContext& ctx)
{
    const auto stats = ctx.writer->stats();
    const bool db_ok = healthy(ctx);
    const auto uptime = std::chrono::duration<double>(std::chrono::steady_clock::now() - ctx.started).count();
    const auto& policy = ctx.connections.policy();
    return {
        {"status", db_ok ? "ok" : "degraded"},
        {"version", CLICKER_VERSION},
        {"study", ctx.study.name},
        {"uptime_s", uptime},
        {"connections", ctx.counters.open_connections.load()},
        {"connection_limits",
         {{"max", policy.max_connections}, {"per_address", policy.per_address}, {"idle", ctx.connections.idle()}}},
        {"sessions_started", ctx.sessions->sessions_started()},
        {"messages_rejected", ctx.counters.messages_rejected.load()},
        {"db",
         {{"status", ctx.writer->healthy() ? "ok" : "failing"},
          {"committed_jobs", stats.committed_jobs},
          {"failed_jobs", stats.failed_jobs},
          {"transactions", stats.transactions},
          {"queued", stats.queued},
          {"queued_max", stats.queued_max},
          // Rows sessions hold back because the database refused them.
          {"rows_waiting", ctx.sessions->rows_waiting()}}},
        {"training",
         {{"live_sessions", ctx.sessions->live_sessions()},
          {"plans_cached", ctx.sessions->plans().size()},
          {"step_lateness", ctx.sessions->lateness().to_json()}}},
    };
}

void add_health_route(web::RouteTable& routes, const ServerContext& context)
{
    routes.add_sync(http::verb::get, "/healthz", [&ctx = context](web::Request&& req) {
        const bool ok = healthy(ctx);
        return web::text_response(ok ? http::status::ok : http::status::service_unavailable, req.version(),
                                  req.keep_alive(), ok ? "{\"status\":\"ok\"}\n" : "{\"status\":\"degraded\"}\n",
                                  "application/json");
    });
}

} // namespace clicker::net
