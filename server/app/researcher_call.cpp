#include "server/app/researcher_call.hpp"

#include "server/researcher/request_auth.hpp"
#include "server/simulate/http_exchange.hpp"

#include <chrono>

namespace clicker::app {

namespace {

namespace http = net::http;

// Sign-in hashes the password (a tenth of a second or more); a withdrawal
// waits for the session to stop and two commits.
constexpr std::chrono::seconds call_timeout{30};

struct Answer {
    std::optional<http::response<http::string_body>> response;
    std::string error;
};

Answer exchange(const ServerAddress& server, http::request<http::string_body> req)
{
    net::asio::io_context ioc;
    net::error_code ec;
    net::tcp::resolver resolver(ioc);
    const auto found = resolver.resolve(server.host, server.port, ec);
    if (ec || found.empty()) {
        return {std::nullopt, "cannot resolve " + server.host + ": " + ec.message()};
    }
    const bool v6 = server.host.find(':') != std::string::npos;
    req.set(http::field::host, (v6 ? "[" + server.host + "]" : server.host) + ":" + server.port);
    req.set(http::field::content_type, "application/json");
    req.prepare_payload();
    Answer out;
    simulate::HttpExchange::run(ioc, found.begin()->endpoint(), std::move(req), call_timeout,
                                [&out](auto response, std::string error) {
                                    out.response = std::move(response);
                                    out.error = std::move(error);
                                });
    ioc.run();
    return out;
}

nlohmann::json body_of(const http::response<http::string_body>& res)
{
    return nlohmann::json::parse(res.body(), nullptr, false);
}

} // namespace

std::optional<ServerAddress> parse_server_url(const std::string& url)
{
    const std::string scheme = "http://";
    if (url.rfind(scheme, 0) != 0) {
        return std::nullopt;
    }
    const std::string rest = url.substr(scheme.size());
    const auto slash = rest.find('/');
    const std::string authority = rest.substr(0, slash);
    std::string prefix = slash == std::string::npos ? "" : rest.substr(slash);
    while (!prefix.empty() && prefix.back() == '/') {
        prefix.pop_back();
    }
    const auto colon = authority.rfind(':');
    if (colon == std::string::npos || colon == 0 || colon + 1 == authority.size()) {
        return std::nullopt;
    }
    std::string host = authority.substr(0, colon);
    if (host.size() > 2 && host.front() == '[' && host.back() == ']') {
        host = host.substr(1, host.size() - 2); // an IPv6 address
    }
    return ServerAddress{host, authority.substr(colon + 1), prefix};
}

std::optional<ServerAddress> server_of_lock_holder(const std::string& holder)
{
    const std::string marker = "--listen ";
    const auto at = holder.find(marker);
    if (at == std::string::npos) {
        return std::nullopt;
    }
    std::string address = holder.substr(at + marker.size());
    address = address.substr(0, address.find_first_of(" \n,"));
    // A server on every address answers on the loopback one.
    if (address.rfind("0.0.0.0:", 0) == 0) {
        address = "127.0.0.1" + address.substr(7);
    } else if (address.rfind("[::]:", 0) == 0) {
        address = "[::1]" + address.substr(4);
    }
    return parse_server_url("http://" + address);
}

CallResult call_as_researcher(const ServerAddress& server, const std::string& researcher, const std::string& password,
                              const std::string& path, const nlohmann::json& body)
{
    http::request<http::string_body> sign_in{http::verb::post, server.prefix + "/api/researcher/sign-in", 11};
    sign_in.body() = nlohmann::json{{"name", researcher}, {"password", password}}.dump();
    const auto signed_in = exchange(server, std::move(sign_in));
    if (!signed_in.response) {
        return {0, nullptr, "the server did not answer the sign-in (" + signed_in.error + ")"};
    }
    const nlohmann::json session = body_of(*signed_in.response);
    if (signed_in.response->result_int() != 200 || !session.is_object() || !session.contains("csrf_token") ||
        !session["csrf_token"].is_string()) {
        return {static_cast<int>(signed_in.response->result_int()), session, "the sign-in was refused"};
    }
    const auto set_cookie = (*signed_in.response)[http::field::set_cookie];
    const std::string cookie(set_cookie.substr(0, set_cookie.find(';')));

    http::request<http::string_body> call{http::verb::post, server.prefix + path, 11};
    call.set(http::field::cookie, cookie);
    call.set(researcher::csrf_header, session["csrf_token"].get<std::string>());
    call.body() = body.dump();
    const auto answered = exchange(server, std::move(call));
    // The sign-in was for this one call.
    http::request<http::string_body> sign_out{http::verb::post, server.prefix + "/api/researcher/sign-out", 11};
    sign_out.set(http::field::cookie, cookie);
    sign_out.set(researcher::csrf_header, session["csrf_token"].get<std::string>());
    (void)exchange(server, std::move(sign_out));
    if (!answered.response) {
        return {0, nullptr, "the server did not answer (" + answered.error + ")"};
    }
    return {static_cast<int>(answered.response->result_int()), body_of(*answered.response), ""};
}

} // namespace clicker::app
