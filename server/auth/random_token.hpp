#pragma once
// Unguessable tokens (sign-in cookies, CSRF tokens) and the digest under
// which a cookie token is stored.

#include <string>
#include <string_view>

namespace clicker::auth {

// 32 random bytes from the OS generator, as 64 lowercase hex digits.
[[nodiscard]] std::string random_token();

// Hex BLAKE2b-256 of a token: what the database keeps instead of the token.
[[nodiscard]] std::string token_digest(std::string_view token);

// Equality that takes the same time wherever the strings first differ.
[[nodiscard]] bool constant_time_equal(std::string_view a, std::string_view b);

} // namespace clicker::auth
