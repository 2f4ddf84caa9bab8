#include "server/researcher/request_auth.hpp"

#include "server/auth/random_token.hpp"
#include "server/clock/wall_clock.hpp"
#include "server/http/cookies.hpp"
#include "server/http/origin.hpp"

#include <chrono>

namespace clicker::researcher {

namespace http = boost::beast::http;

std::int64_t now_us() { return clock::wall_now_us(); }

std::string session_token(const web::Request& request)
{
    // The shared RFC 6265 reader; our own token is 64 hex digits, so
    // anything else is simply no session.
    const auto header = request[http::field::cookie];
    const auto value = web::cookie_value(std::string_view(header.data(), header.size()), researcher_cookie);
    if (!value || value->size() != 64 || value->find_first_not_of("0123456789abcdef") != std::string::npos) {
        return {};
    }
    return *value;
}

std::optional<auth::SignInSession> signed_in(const auth::SignInSessions& sessions, const web::Request& request)
{
    return sessions.find(session_token(request), now_us());
}

bool csrf_matches(const web::Request& request, const auth::SignInSession& session)
{
    const auto header = request[csrf_header];
    return !header.empty() && auth::constant_time_equal(std::string_view(header.data(), header.size()), session.csrf_token);
}

bool same_origin(const web::Request& request) { return web::same_origin(request); }

bool over_tls(const web::Request& request) { return request["X-Forwarded-Proto"] == "https"; }

std::string client_address(const web::Request& request)
{
    // The connection resolved it (a trusted proxy's client, or the peer).
    const std::string peer(request["X-Clicker-Peer"]);
    return peer.empty() ? std::string("unknown") : peer;
}

std::string session_set_cookie(std::string_view token, bool secure, std::string_view path)
{
    std::string out(researcher_cookie);
    out += '=';
    out += token;
    out += "; Path=";
    out += path;
    out += "; Max-Age=" + std::to_string(auth::SignInSessions::lifetime_us / 1000000) + "; HttpOnly; SameSite=Strict";
    if (secure) {
        out += "; Secure";
    }
    return out;
}

std::string session_clear_cookie(bool secure, std::string_view path)
{
    std::string out(researcher_cookie);
    out += "=; Path=";
    out += path;
    out += "; Max-Age=0; HttpOnly; SameSite=Strict";
    if (secure) {
        out += "; Secure";
    }
    return out;
}

} // namespace clicker::researcher
