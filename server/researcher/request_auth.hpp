#pragma once
// Reading a researcher request: its sign-in cookie, CSRF header, client
// address and whether it came over TLS; and the cookies the area sets.

#include "server/auth/sign_in_sessions.hpp"
#include "server/http/request.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace clicker::researcher {

inline constexpr std::string_view researcher_cookie = "clicker_researcher";
inline constexpr std::string_view csrf_header = "X-CSRF-Token";

// Microseconds since the Unix epoch (session expiry is wall-clock time).
[[nodiscard]] std::int64_t now_us();

// The signed-in session for this request's cookie, or nullopt.
[[nodiscard]] std::optional<auth::SignInSession> signed_in(const auth::SignInSessions& sessions,
                                                           const web::Request& request);
// The cookie's token (empty when absent or malformed).
[[nodiscard]] std::string session_token(const web::Request& request);

// True when the request's X-CSRF-Token equals the session's token.
[[nodiscard]] bool csrf_matches(const web::Request& request, const auth::SignInSession& session);

// A state-changing request from another site is refused even before the
// CSRF check: an Origin header, when present, must name this host.
[[nodiscard]] bool same_origin(const web::Request& request);

// Served over TLS: the reverse proxy (deploy/Caddyfile) says X-Forwarded-Proto: https.
[[nodiscard]] bool over_tls(const web::Request& request);

// The client's address: the peer address the connection recorded
// (X-Clicker-Peer, set by the server, never by the client), or, when the peer
// is the local reverse proxy, the last X-Forwarded-For entry it appended.
[[nodiscard]] std::string client_address(const web::Request& request);

// `path`: the server's path prefix (serve --path-prefix).
[[nodiscard]] std::string session_set_cookie(std::string_view token, bool secure, std::string_view path = "/");
[[nodiscard]] std::string session_clear_cookie(bool secure, std::string_view path = "/");

} // namespace clicker::researcher
