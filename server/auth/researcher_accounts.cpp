#include "server/auth/researcher_accounts.hpp"

#include <SQLiteCpp/Database.h>
#include <SQLiteCpp/Statement.h>

#include <stdexcept>

namespace clicker::auth {

bool valid_researcher_name(std::string_view name)
{
    if (name.empty() || name.size() > 64) {
        return false;
    }
    for (const char c : name) {
        const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
                        c == '_' || c == '-';
        if (!ok) {
            return false;
        }
    }
    return true;
}

void add_researcher(SQLite::Database& db, const std::string& name, const std::string& password_hash,
                    std::int64_t now_us)
{
    SQLite::Statement exists(db, "SELECT 1 FROM researchers WHERE name = ?");
    exists.bind(1, name);
    if (exists.executeStep()) {
        throw std::runtime_error("a researcher named '" + name + "' already exists");
    }
    SQLite::Statement insert(db, "INSERT INTO researchers (name, password_hash, created_us) VALUES (?, ?, ?)");
    insert.bind(1, name);
    insert.bind(2, password_hash);
    insert.bind(3, static_cast<std::int64_t>(now_us));
    insert.exec();
}

std::optional<std::string> password_hash_of(SQLite::Database& db, const std::string& name)
{
    SQLite::Statement q(db, "SELECT password_hash FROM researchers WHERE name = ?");
    q.bind(1, name);
    if (!q.executeStep()) {
        return std::nullopt;
    }
    return q.getColumn(0).getString();
}

void store_session(SQLite::Database& db, const SignInSession& s)
{
    SQLite::Statement insert(db, "INSERT INTO researcher_sessions (token_hash, researcher, csrf_token, created_us, "
                                 "expires_us) VALUES (?, ?, ?, ?, ?)");
    insert.bind(1, s.token_hash);
    insert.bind(2, s.researcher);
    insert.bind(3, s.csrf_token);
    insert.bind(4, static_cast<std::int64_t>(s.created_us));
    insert.bind(5, static_cast<std::int64_t>(s.expires_us));
    insert.exec();
}

void end_session(SQLite::Database& db, const std::string& token_hash, std::int64_t now_us)
{
    SQLite::Statement update(db, "UPDATE researcher_sessions SET ended_us = ? WHERE token_hash = ? AND ended_us IS NULL");
    update.bind(1, static_cast<std::int64_t>(now_us));
    update.bind(2, token_hash);
    update.exec();
}

std::vector<SignInSession> active_sessions(SQLite::Database& db, std::int64_t now_us)
{
    SQLite::Statement q(db, "SELECT token_hash, researcher, csrf_token, created_us, expires_us FROM researcher_sessions "
                            "WHERE ended_us IS NULL AND expires_us > ? ORDER BY created_us");
    q.bind(1, static_cast<std::int64_t>(now_us));
    std::vector<SignInSession> out;
    while (q.executeStep()) {
        out.push_back(SignInSession{q.getColumn(0).getString(), q.getColumn(1).getString(), q.getColumn(2).getString(),
                                    q.getColumn(3).getInt64(), q.getColumn(4).getInt64()});
    }
    return out;
}

std::string_view outcome_name(SignInOutcome outcome)
{
    switch (outcome) {
    case SignInOutcome::signed_in: return "signed_in";
    case SignInOutcome::wrong_password: return "wrong_password";
    case SignInOutcome::unknown_user: return "unknown_user";
    case SignInOutcome::rate_limited: return "rate_limited";
    }
    return "unknown_user";
}

void record_sign_in(SQLite::Database& db, const std::string& name, const std::string& address, SignInOutcome outcome,
                    std::int64_t now_us)
{
    SQLite::Statement insert(db, "INSERT INTO researcher_sign_ins (researcher, address, outcome, at_us) VALUES (?, ?, ?, ?)");
    insert.bind(1, name);
    insert.bind(2, address);
    insert.bind(3, std::string(outcome_name(outcome)));
    insert.bind(4, static_cast<std::int64_t>(now_us));
    insert.exec();
}

} // namespace clicker::auth
