#include "server/researcher/withdrawal_routes.hpp"

#include "server/researcher/route_helpers.hpp"

#include <spdlog/spdlog.h>

namespace clicker::researcher {

namespace http = boost::beast::http;

namespace {

ParticipantRights::Answer answer_to(RequestPtr req, web::Respond respond)
{
    return [req = std::move(req), respond = std::move(respond)](int status, nlohmann::json body) {
        respond(json_answer(*req, static_cast<http::status>(status), body));
    };
}

} // namespace

void add_withdrawal_routes(web::RouteTable& routes, const std::shared_ptr<ResearcherArea>& area,
                           const ParticipantRights& rights)
{
    if (rights.withdraw) {
        routes.add(web::Route{
            http::verb::post, "/api/researcher/withdraw", false,
            guarded(area, [withdraw = rights.withdraw](const Area&, RequestPtr req, const auth::SignInSession& s,
                                                       web::Respond respond) {
                std::string problem;
                const auto request = withdrawal::parse_withdrawal(nlohmann::json::parse(req->body(), nullptr, false), problem);
                if (!request) {
                    respond(error_answer(*req, http::status::bad_request, problem));
                    return;
                }
                spdlog::info("researcher '{}' withdraws a participant", s.researcher);
                withdraw(*request, s.researcher, answer_to(req, std::move(respond)));
            })});
    }
    if (rights.unlink_ids) {
        routes.add(web::Route{
            http::verb::post, "/api/researcher/unlink-ids", false,
            guarded(area, [unlink = rights.unlink_ids](const Area&, RequestPtr req, const auth::SignInSession& s,
                                                       web::Respond respond) {
                std::string problem;
                auto request = withdrawal::parse_unlink(nlohmann::json::parse(req->body(), nullptr, false), problem);
                if (!request) {
                    respond(error_answer(*req, http::status::bad_request, problem));
                    return;
                }
                request->unlinked_by = s.researcher;
                spdlog::info("researcher '{}' unlinks the panel ids of {}", s.researcher, request->study);
                unlink(std::move(*request), answer_to(req, std::move(respond)));
            })});
    }
}

} // namespace clicker::researcher
