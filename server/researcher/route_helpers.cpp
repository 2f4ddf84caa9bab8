#include "server/researcher/route_helpers.hpp"

#include "server/http/responses.hpp"
#include "server/http/static_files.hpp"
#include "server/researcher/request_auth.hpp"

namespace clicker::researcher {

namespace http = boost::beast::http;

http::response<http::string_body> json_answer(const web::Request& req, http::status status, const nlohmann::json& body)
{
    // Replace invalid UTF-8 instead of throwing: text in the database came from browsers.
    return web::text_response(status, req.version(), req.keep_alive(),
                              body.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n",
                              "application/json");
}

http::response<http::string_body> error_answer(const web::Request& req, http::status status, std::string_view message)
{
    return json_answer(req, status, nlohmann::json{{"error", message}});
}

web::RouteHandler guarded(const Area& area, AuthedHandler handler)
{
    return [area, handler = std::move(handler)](web::Request&& request, web::Respond respond) {
        auto req = std::make_shared<web::Request>(std::move(request));
        const auto session = signed_in(area->sessions, *req);
        if (!session) {
            respond(error_answer(*req, http::status::unauthorized, "sign in first"));
            return;
        }
        if (req->method() != http::verb::get && (!same_origin(*req) || !csrf_matches(*req, *session))) {
            respond(error_answer(*req, http::status::forbidden, "missing or wrong CSRF token"));
            return;
        }
        handler(area, req, *session, respond);
    };
}

std::optional<std::string> query_param(std::string_view target, std::string_view name, bool& malformed)
{
    malformed = false;
    std::string_view query = web::query_of(target);
    while (!query.empty()) {
        const auto amp = query.find('&');
        const std::string_view pair = query.substr(0, amp);
        query = amp == std::string_view::npos ? std::string_view{} : query.substr(amp + 1);
        const auto eq = pair.find('=');
        if (pair.substr(0, eq) != name || eq == std::string_view::npos) {
            continue;
        }
        std::string decoded;
        if (!web::percent_decode(pair.substr(eq + 1), decoded)) {
            malformed = true;
            return std::nullopt;
        }
        return decoded;
    }
    return std::nullopt;
}

} // namespace clicker::researcher
