#include "server/researcher/preview_routes.hpp"

#include "server/http/cookies.hpp"
#include "server/researcher/request_auth.hpp"
#include "server/researcher/researcher_area.hpp"
#include "server/researcher/route_helpers.hpp"

#include <spdlog/spdlog.h>

namespace clicker::researcher {

namespace http = boost::beast::http;

void add_preview_route(web::RouteTable& routes, const std::shared_ptr<ResearcherArea>& area, StartPreview start)
{
    if (!start) {
        return;
    }
    routes.add(web::Route{
        http::verb::post, "/api/researcher/preview", false,
        guarded(area, [start = std::move(start)](const Area& a, RequestPtr req, const auth::SignInSession& s,
                                                 web::Respond respond) {
            const auto body = nlohmann::json::parse(req->body(), nullptr, false);
            if (!body.is_object() || !body.contains("cell") || !body["cell"].is_number_integer()) {
                respond(error_answer(*req, http::status::bad_request, "send JSON {\"cell\": the cell's number, from 0}"));
                return;
            }
            const int cell = body["cell"].get<int>();
            spdlog::info("researcher '{}' previews cell {}", s.researcher, cell);
            start(cell, [req, respond, secure = over_tls(*req), path = a->cookie_path, cell](flow::Reply reply) {
                if (reply.status != 200) {
                    respond(json_answer(*req, static_cast<http::status>(reply.status), reply.body));
                    return;
                }
                auto res = json_answer(*req, http::status::ok, {{"cell", cell}, {"page", "../"}});
                res.set(http::field::set_cookie, web::participant_set_cookie(reply.token, secure, path));
                respond(std::move(res));
            });
        })});
}

} // namespace clicker::researcher
