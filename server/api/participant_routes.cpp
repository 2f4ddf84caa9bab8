#include "server/api/participant_routes.hpp"

#include "server/flow/flow_engine.hpp"
#include "server/http/cookies.hpp"
#include "server/http/responses.hpp"
#include "server/participants/query_string.hpp"

#include <charconv>

namespace clicker::api {

namespace {

namespace http = boost::beast::http;
using nlohmann::json;

constexpr std::size_t max_body = 256 * 1024;

bool secure_request(const web::Request& req)
{
    const auto proto = req.find("X-Forwarded-Proto");
    return proto != req.end() && proto->value() == "https";
}

std::string token_of(const web::Request& req)
{
    const auto cookie = req.find(http::field::cookie);
    if (cookie == req.end()) {
        return {};
    }
    return web::cookie_value(cookie->value(), web::participant_cookie).value_or("");
}

// A refused link, a lost participant or a failed write answer with the
// study's title and wording too, so the page can say what happened in the
// study's words (there is no View to take them from).
void add_wording(flow::Reply& reply, const study::Study& study)
{
    const bool page_error = reply.status == 400 || reply.status == 401 || reply.status == 503;
    if (page_error && reply.body.is_object() && !reply.body.contains("strings")) {
        reply.body["study"] = {{"title", study.title}};
        reply.body["strings"] = study.strings;
    }
}

http::message_generator answer(const web::Request& req, flow::Reply reply, bool secure, const study::Study& study,
                               const std::string& cookie_path)
{
    add_wording(reply, study);
    auto res = web::text_response(static_cast<http::status>(reply.status), req.version(), req.keep_alive(),
                                  reply.body.dump() + "\n", "application/json");
    res.set(http::field::cache_control, "no-store");
    if (!reply.token.empty()) {
        res.set(http::field::set_cookie, web::participant_set_cookie(reply.token, secure, cookie_path));
    }
    return res;
}

flow::ReplyFn replier(const study::Study& served, const std::string& cookie_path, const web::Request& req,
                     web::Respond respond)
{
    // Keep what the answer needs; the request itself is moved away.
    auto shell = std::make_shared<web::Request>();
    shell->version(req.version());
    shell->keep_alive(req.keep_alive());
    const bool secure = secure_request(req);
    // The study outlives every request; the cookie path is copied.
    const study::Study* study = &served;
    return [shell, secure, study, cookie_path, respond = std::move(respond)](flow::Reply reply) {
        respond(answer(*shell, std::move(reply), secure, *study, cookie_path));
    };
}

flow::Reply bad(std::string message) { return {400, {{"error", std::move(message)}}, ""}; }

// The client's address, as the connection set it (never the client itself).
std::string client_of(const web::Request& req)
{
    const auto peer = req.find("X-Clicker-Peer");
    return peer == req.end() ? std::string() : std::string(peer->value());
}

} // namespace

void add_participant_routes(web::RouteTable& routes, flow::FlowEngine& engine, const study::Study& study,
                            const std::string& cookie_path)
{
    routes.add(web::Route{http::verb::post, "/api/participants", false,
                          [&engine, &study, cookie_path](web::Request&& req, web::Respond respond) {
                              auto reply = replier(study, cookie_path, req, std::move(respond));
                              if (req.body().size() > max_body) {
                                  reply(bad("request too large"));
                                  return;
                              }
                              const json body = json::parse(req.body(), nullptr, false);
                              if (body.is_discarded() || !body.is_object() ||
                                  (body.contains("query") && !body["query"].is_string())) {
                                  reply(bad("expected {\"query\": \"...\"}"));
                                  return;
                              }
                              std::string query = body.value("query", "");
                              if (!query.empty() && query.front() == '?') {
                                  query.erase(0, 1);
                              }
                              engine.start(participants::parse_query(query), token_of(req), client_of(req),
                                           std::move(reply));
                          }});
    routes.add(web::Route{http::verb::get, "/api/flow", false,
                          [&engine, &study, cookie_path](web::Request&& req, web::Respond respond) {
                              auto reply = replier(study, cookie_path, req, std::move(respond));
                              engine.view(token_of(req), std::move(reply));
                          }});
    routes.add(web::Route{http::verb::post, "/api/phases/", true,
                          [&engine, &study, cookie_path](web::Request&& req, web::Respond respond) {
                              auto reply = replier(study, cookie_path, req, std::move(respond));
                              const std::string_view path = web::path_of(req.target());
                              const std::string_view tail = path.substr(std::string_view("/api/phases/").size());
                              int index = -1;
                              const auto [end, ec] = std::from_chars(tail.data(), tail.data() + tail.size(), index);
                              if (ec != std::errc{} || end != tail.data() + tail.size() || index < 0) {
                                  reply({404, {{"error", "no such phase"}}, ""});
                                  return;
                              }
                              if (req.body().size() > max_body) {
                                  reply(bad("request too large"));
                                  return;
                              }
                              const json body = json::parse(req.body(), nullptr, false);
                              if (body.is_discarded() || !body.is_object()) {
                                  reply(bad("expected a JSON object"));
                                  return;
                              }
                              engine.submit(token_of(req), index, body, std::move(reply));
                          }});
}

} // namespace clicker::api
