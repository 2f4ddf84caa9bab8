#pragma once
// Signed-in researchers, in memory, so checking a request's cookie never
// touches the database on an I/O thread. The database keeps a copy (written
// through the Writer) so sessions survive a restart; the server loads the
// active ones at start.

#include <cstddef>
#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <string>

namespace clicker::auth {

struct SignInSession {
    std::string token_hash; // token_digest(cookie token)
    std::string researcher;
    std::string csrf_token; // sent back in X-CSRF-Token on every state-changing request
    std::int64_t created_us = 0;
    std::int64_t expires_us = 0;
};

struct IssuedSession {
    std::string token; // the cookie value: only ever in the Set-Cookie header
    SignInSession session;
};

class SignInSessions {
public:
    // 12 hours: a working day, then sign in again.
    static constexpr std::int64_t lifetime_us = 12LL * 3600 * 1000 * 1000;
    // A bound on memory; the oldest session goes when a new one would exceed it.
    static constexpr std::size_t capacity = 1000;

    [[nodiscard]] IssuedSession issue(const std::string& researcher, std::int64_t now_us);
    // The session for a cookie token, if it exists and has not expired.
    [[nodiscard]] std::optional<SignInSession> find(const std::string& token, std::int64_t now_us) const;
    // Removes and returns the session (sign-out).
    std::optional<SignInSession> end(const std::string& token);
    // Adds a session loaded from the database.
    void restore(const SignInSession& session);
    [[nodiscard]] std::size_t size() const;

private:
    void insert_locked(const SignInSession& session);

    mutable std::mutex mutex_;
    std::map<std::string, SignInSession> by_hash_;
};

} // namespace clicker::auth
