#pragma once
// Researcher passwords: Argon2id through libsodium's crypto_pwhash_str, which
// stores algorithm, parameters and salt in the one string it returns.

#include <string>
#include <string_view>

namespace clicker::auth {

// The interactive limits (64 MiB, 2 passes): about 0.1-0.3 s on one core,
// which is why callers run it on a worker thread, never on an I/O thread.
// Throws std::runtime_error if libsodium cannot start or runs out of memory.
[[nodiscard]] std::string hash_password(std::string_view password);

// True when `password` matches `stored` (a hash_password result). A
// malformed stored string is simply no match.
[[nodiscard]] bool verify_password(std::string_view password, const std::string& stored);

// Passwords shorter than this are refused by `clicker admin add-user`.
inline constexpr std::size_t minimum_password_length = 10;
// Longer inputs are refused before hashing (a cheap bound on the work).
inline constexpr std::size_t maximum_password_length = 1024;

} // namespace clicker::auth
