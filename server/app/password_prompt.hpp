#pragma once
// Reading a password for clicker admin: on a terminal without echo (twice
// when `confirm`), or one line from stdin for scripts
// (`printf '%s\n' "$pw" | clicker admin ...`).

#include <optional>
#include <string>

namespace clicker::app {

// nullopt (after printing why, prefixed with `who`) when none was given, the
// two differ, or its length is outside the accounts' limits.
[[nodiscard]] std::optional<std::string> read_password(const char* who, bool confirm = true);

} // namespace clicker::app
