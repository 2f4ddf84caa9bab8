#pragma once
// A random session UUID (the key of all its research data), from Boost's
// generator; session::IdSource is what callers use to draw ids and seeds.

#include <string>

namespace clicker::session {

[[nodiscard]] std::string new_session_id();

} // namespace clicker::session
