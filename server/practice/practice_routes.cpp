#include "server/practice/practice_routes.hpp"

#include "server/http/cookies.hpp"
#include "server/http/responses.hpp"

#include <memory>

namespace clicker::practice {

namespace {

namespace http = boost::beast::http;
using nlohmann::json;

// A move or an answer is a few fields; anything bigger is not from our page.
constexpr std::size_t max_body = 4 * 1024;

std::string token_of(const web::Request& req)
{
    const auto cookie = req.find(http::field::cookie);
    if (cookie == req.end()) {
        return {};
    }
    return web::cookie_value(cookie->value(), web::participant_cookie).value_or("");
}

// Keeps what the answer needs; the request itself is moved away.
PracticeReplyFn replier(const web::Request& req, web::Respond respond)
{
    const unsigned version = req.version();
    const bool keep_alive = req.keep_alive();
    return [version, keep_alive, respond = std::move(respond)](PracticeReply reply) {
        auto res = web::text_response(static_cast<http::status>(reply.status), version, keep_alive,
                                      reply.body.dump() + "\n", "application/json");
        res.set(http::field::cache_control, "no-store");
        respond(std::move(res));
    };
}

using Input = void (PracticeService::*)(const std::string&, const json&, PracticeReplyFn);

web::RouteHandler input_route(std::shared_ptr<PracticeService> service, Input input)
{
    return [service = std::move(service), input](web::Request&& req, web::Respond respond) {
        auto reply = replier(req, std::move(respond));
        if (req.body().size() > max_body) {
            reply({413, {{"error", "request too large"}}});
            return;
        }
        const json body = json::parse(req.body(), nullptr, false);
        if (body.is_discarded() || !body.is_object()) {
            reply({400, {{"error", "expected a JSON object"}}});
            return;
        }
        ((*service).*input)(token_of(req), body, std::move(reply));
    };
}

} // namespace

void add_practice_routes(web::RouteTable& routes, flow::TrainingGateway& gateway, storage::Writer& writer,
                         const study::Study& study, PracticeService::Clock clock)
{
    auto service = std::make_shared<PracticeService>(gateway, writer, study, std::move(clock));
    routes.add(web::Route{http::verb::get, "/api/practice", false,
                          [service](web::Request&& req, web::Respond respond) {
                              service->view(token_of(req), replier(req, std::move(respond)));
                          }});
    routes.add(web::Route{http::verb::post, "/api/practice/move", false, input_route(service, &PracticeService::move)});
    routes.add(web::Route{http::verb::post, "/api/practice/answer", false,
                          input_route(service, &PracticeService::answer)});
}

} // namespace clicker::practice
