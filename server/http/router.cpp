#include "server/http/router.hpp"

#include "server/http/file_response.hpp"
#include "server/http/responses.hpp"
#include "server/http/static_files.hpp"
#include "server/http/study_files.hpp"
#include "server/net/server_context.hpp"
#include "server/storage/writer.hpp"

#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>


namespace clicker::web {

namespace http = boost::beast::http;

namespace {

http::message_generator healthz(net::ServerContext& ctx, Request&& req)
{
    const auto stats = ctx.writer->stats();
    const bool db_ok = ctx.writer->healthy();
    const auto uptime = std::chrono::duration<double>(std::chrono::steady_clock::now() - ctx.started).count();
    nlohmann::json body{
        {"status", db_ok ? "ok" : "degraded"},
        {"version", CLICKER_VERSION},
        {"study", ctx.study.name},
        {"uptime_s", uptime},
        {"connections", ctx.counters.open_connections.load()},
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
    return text_response(db_ok ? http::status::ok : http::status::service_unavailable, req.version(),
                         req.keep_alive(), body.dump() + "\n", "application/json");
}

http::message_generator static_file(net::ServerContext& ctx, Request&& req)
{
    const ResolvedFile file = resolve_static_path(ctx.web_root, req.target());
    if (file.status == Resolution::bad_request) {
        return text_response(http::status::bad_request, req.version(), req.keep_alive(), "bad request path\n");
    }
    // web/researcher/ is served only by the researcher routes (behind sign-in),
    // whatever spelling of the path reached this fallback.
    if (file.status == Resolution::not_found ||
        file.path.lexically_relative(ctx.web_root).begin()->string() == "researcher") {
        return text_response(http::status::not_found, req.version(), req.keep_alive(), "not found\n");
    }
    // Only a study that recruits on MTurk needs its pages to post a form off-site.
    const bool mturk_page = ctx.study.recruitment.mturk && mime_type(file.path).substr(0, 9) == "text/html";
    return file_response(req, file.path, mturk_page ? mturk_content_security_policy : content_security_policy);
}

} // namespace

bool is_websocket_endpoint(std::string_view target) { return path_of(target) == "/ws"; }

void add_core_routes(RouteTable& table)
{
    table.add_sync(http::verb::get, "/healthz", healthz);
    add_study_file_routes(table);
}

void handle_request(net::ServerContext& context, Request&& request, Respond respond)
{
    const unsigned version = request.version();
    const bool keep_alive = request.keep_alive();
    context.counters.http_requests.fetch_add(1, std::memory_order_relaxed);
    try {
        bool path_known = false;
        const std::string path(path_of(request.target()));
        if (const Route* route = context.routes.find(request.method(), path, path_known)) {
            route->handler(context, std::move(request), respond);
            return;
        }
        if (path_known || (request.method() != http::verb::get && request.method() != http::verb::head)) {
            auto res = text_response(http::status::method_not_allowed, version, keep_alive, "method not allowed\n");
            respond(std::move(res));
            return;
        }
        respond(static_file(context, std::move(request)));
    } catch (const std::exception& e) {
        // One catch at the request boundary: a bug answers 500, the server lives on.
        spdlog::error("request {}: {}", std::string(request.target()), e.what());
        respond(text_response(http::status::internal_server_error, version, false, "internal error\n"));
    }
}

} // namespace clicker::web
