#include "server/net/health.hpp"

#include "server/http/responses.hpp"
#include "server/net/server_context.hpp"
#include "server/storage/writer.hpp"

#include <nlohmann/json.hpp>

namespace clicker::net {

void add_health_route(web::RouteTable& routes, const ServerContext& context)
{
    routes.add_sync(http::verb::get, "/healthz", [&ctx = context](web::Request&& req) {
        const auto stats = ctx.writer->stats();
        // Degraded while the writer fails, and until every row a session held
        // back for a retry is stored.
        const std::int64_t waiting = ctx.sessions->rows_waiting();
        const bool db_ok = ctx.writer->healthy() && waiting == 0;
        const auto uptime = std::chrono::duration<double>(std::chrono::steady_clock::now() - ctx.started).count();
        nlohmann::json body{
            {"status", db_ok ? "ok" : "degraded"},
            {"version", CLICKER_VERSION},
            {"study", ctx.study.name},
            {"uptime_s", uptime},
            {"connections", ctx.counters.open_connections.load()},
            {"sessions_started", ctx.sessions->sessions_started()},
            {"messages_rejected", ctx.counters.messages_rejected.load()},
            {"db",
             {{"status", db_ok ? "ok" : "failing"},
              {"committed_jobs", stats.committed_jobs},
              {"failed_jobs", stats.failed_jobs},
              {"transactions", stats.transactions},
              {"queued", stats.queued},
              {"rows_waiting", waiting}}},
            {"training",
             {{"live_sessions", ctx.sessions->live_sessions()},
              {"plans_cached", ctx.sessions->plans().size()},
              {"step_lateness", ctx.sessions->lateness().to_json()}}},
        };
        return web::text_response(db_ok ? http::status::ok : http::status::service_unavailable, req.version(),
                                  req.keep_alive(), body.dump() + "\n", "application/json");
    });
}

} // namespace clicker::net
