#include "server/researcher/request_auth.hpp"

#include "server/auth/random_token.hpp"
#include "server/http/cookies.hpp"

#include <chrono>

namespace clicker::researcher {

namespace http = boost::beast::http;

std::int64_t now_us()
{
    return std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::system_clock::now().time_since_epoch())
        .count();
}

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

bool same_origin(const web::Request& request)
{
    const auto origin = request[http::field::origin];
    if (origin.empty()) {
        return true; // same-origin fetches from old browsers; CSRF token still required
    }
    const auto host = request[http::field::host];
    const std::string_view o(origin.data(), origin.size());
    const std::string_view h(host.data(), host.size());
    return o == "http://" + std::string(h) || o == "https://" + std::string(h);
}

bool over_tls(const web::Request& request) { return request["X-Forwarded-Proto"] == "https"; }

std::string client_address(const web::Request& request)
{
    const std::string peer(request["X-Clicker-Peer"]);
    const bool local_proxy = peer == "127.0.0.1" || peer == "::1" || peer == "::ffff:127.0.0.1";
    const std::string forwarded(request["X-Forwarded-For"]);
    if (local_proxy && !forwarded.empty()) {
        std::string last = forwarded.substr(forwarded.rfind(',') == std::string::npos ? 0 : forwarded.rfind(',') + 1);
        while (!last.empty() && last.front() == ' ') {
            last.erase(0, 1);
        }
        if (!last.empty() && last.size() <= 64) {
            return last;
        }
    }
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
