#pragma once
// Random identifiers: a session's UUID (the key of all its research data) and
// its seed (stored, so the session's random choices can be reproduced).

#include <cstdint>
#include <string>

namespace clicker::session {

[[nodiscard]] std::string new_session_id();
[[nodiscard]] std::uint64_t new_seed();

} // namespace clicker::session
