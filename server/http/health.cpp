#include "server/http/health.hpp"

#include "server/net/server_context.hpp"
#include "server/storage/writer.hpp"

#include <chrono>

namespace clicker::web {

bool healthy(const net::ServerContext& ctx) { return ctx.writer->healthy(); }

nlohmann::json health_report(const net::ServerContext& ctx)
{
    const auto stats = ctx.writer->stats();
    const bool db_ok = ctx.writer->healthy();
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
        {"sessions_started", ctx.counters.sessions_started.load()},
        {"messages_rejected", ctx.counters.messages_rejected.load()},
        {"db",
         {{"status", db_ok ? "ok" : "failing"},
          {"committed_jobs", stats.committed_jobs},
          {"failed_jobs", stats.failed_jobs},
          {"transactions", stats.transactions},
          {"queued", stats.queued}}},
        {"training",
         {{"live_sessions", ctx.training_sessions.size()},
          {"plans_cached", ctx.plans.size()},
          {"step_lateness", ctx.step_lateness.to_json()}}},
    };
}

} // namespace clicker::web
