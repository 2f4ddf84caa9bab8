#include "server/http/router.hpp"

#include "server/http/file_response.hpp"
#include "server/http/responses.hpp"
#include "server/http/static_files.hpp"

#include <spdlog/spdlog.h>

namespace clicker::web {

namespace http = boost::beast::http;

bool is_websocket_endpoint(std::string_view target) { return path_of(target) == "/ws"; }

SyncHandler static_site(std::filesystem::path web_root, bool mturk_pages)
{
    return [web_root = std::move(web_root), mturk_pages](Request&& req) -> http::message_generator {
        const ResolvedFile file = resolve_static_path(web_root, req.target());
        if (file.status == Resolution::bad_request) {
            return text_response(http::status::bad_request, req.version(), req.keep_alive(), "bad request path\n");
        }
        // web/researcher/ is served only by the researcher routes (behind sign-in),
        // whatever spelling of the path reached this fallback.
        if (file.status == Resolution::not_found ||
            file.path.lexically_relative(web_root).begin()->string() == "researcher") {
            return text_response(http::status::not_found, req.version(), req.keep_alive(), "not found\n");
        }
        // Only a study that recruits on MTurk needs its pages to post a form off-site.
        const bool mturk_page = mturk_pages && mime_type(file.path).substr(0, 9) == "text/html";
        return file_response(req, file.path, mturk_page ? mturk_content_security_policy : content_security_policy);
    };
}

void handle_request(const RouteTable& routes, Request&& request, Respond respond)
{
    const unsigned version = request.version();
    const bool keep_alive = request.keep_alive();
    try {
        bool path_known = false;
        const std::string path(path_of(request.target()));
        if (const Route* route = routes.find(request.method(), path, path_known)) {
            route->handler(std::move(request), respond);
            return;
        }
        if (path_known || (request.method() != http::verb::get && request.method() != http::verb::head)) {
            respond(text_response(http::status::method_not_allowed, version, keep_alive, "method not allowed\n"));
            return;
        }
        if (!routes.fallback()) {
            respond(text_response(http::status::not_found, version, keep_alive, "not found\n"));
            return;
        }
        respond(routes.fallback()(std::move(request)));
    } catch (const std::exception& e) {
        // One catch at the request boundary: a bug answers 500, the server lives on.
        spdlog::error("request {}: {}", std::string(request.target()), e.what());
        respond(text_response(http::status::internal_server_error, version, false, "internal error\n"));
    }
}

} // namespace clicker::web
