#pragma once
// The researcher tables of migrations/0004_researchers.sql: accounts, sign-in
// sessions and the log of sign-in attempts. Plain functions on a connection:
// reads take a read-only connection, writes run inside a Writer job.

#include "server/auth/sign_in_sessions.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace SQLite {
class Database;
}

namespace clicker::auth {

// 1-64 characters from A-Z a-z 0-9 . _ - (safe in logs and file names).
[[nodiscard]] bool valid_researcher_name(std::string_view name);

// Inserts an account; throws std::runtime_error if the name is taken.
void add_researcher(SQLite::Database& db, const std::string& name, const std::string& password_hash,
                    std::int64_t now_us);

// The stored hash, or nullopt for an unknown name.
[[nodiscard]] std::optional<std::string> password_hash_of(SQLite::Database& db, const std::string& name);

void store_session(SQLite::Database& db, const SignInSession& session);
void end_session(SQLite::Database& db, const std::string& token_hash, std::int64_t now_us);
// Sessions not ended and not expired at now_us (loaded when the server starts).
[[nodiscard]] std::vector<SignInSession> active_sessions(SQLite::Database& db, std::int64_t now_us);

enum class SignInOutcome { signed_in, wrong_password, unknown_user, rate_limited };
[[nodiscard]] std::string_view outcome_name(SignInOutcome outcome);
void record_sign_in(SQLite::Database& db, const std::string& name, const std::string& address,
                    SignInOutcome outcome, std::int64_t now_us);

} // namespace clicker::auth
