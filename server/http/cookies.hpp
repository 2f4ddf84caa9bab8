#pragma once
// Reading and writing the participant's cookie. The participant's opaque
// token lives in `clicker_participant` (HttpOnly, SameSite=Lax so the panel's
// top-level redirect GET carries it, Path=/ or the path prefix, Secure over TLS).

#include <optional>
#include <string>
#include <string_view>

namespace clicker::web {

inline constexpr std::string_view participant_cookie = "clicker_participant";

// The value of cookie `name` in a Cookie request header ("a=1; b=2"), or
// nullopt. Tolerates extra spaces and empty pairs, takes the first match,
// strips one pair of surrounding double quotes (RFC 6265 allows them).
// Values with control characters, spaces, ',', ';' or '\\' are refused.
[[nodiscard]] std::optional<std::string> cookie_value(std::string_view cookie_header, std::string_view name);

// A Set-Cookie value for the participant token. `secure` adds Secure (the
// request came over TLS or X-Forwarded-Proto: https); `path` is the server's
// path prefix (serve --path-prefix), so studies behind one host keep apart.
[[nodiscard]] std::string participant_set_cookie(std::string_view token, bool secure, std::string_view path = "/");

} // namespace clicker::web
