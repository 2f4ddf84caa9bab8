#include "server/auth/sign_in_sessions.hpp"

#include "server/auth/random_token.hpp"

#include <algorithm>

namespace clicker::auth {

IssuedSession SignInSessions::issue(const std::string& researcher, std::int64_t now_us)
{
    IssuedSession issued;
    issued.token = random_token();
    issued.session = SignInSession{token_digest(issued.token), researcher, random_token(), now_us, now_us + lifetime_us};
    std::lock_guard lock(mutex_);
    std::erase_if(by_hash_, [now_us](const auto& entry) { return entry.second.expires_us <= now_us; });
    insert_locked(issued.session);
    return issued;
}

void SignInSessions::insert_locked(const SignInSession& session)
{
    while (by_hash_.size() >= capacity) {
        const auto oldest = std::min_element(by_hash_.begin(), by_hash_.end(), [](const auto& a, const auto& b) {
            return a.second.created_us < b.second.created_us;
        });
        by_hash_.erase(oldest);
    }
    by_hash_[session.token_hash] = session;
}

std::optional<SignInSession> SignInSessions::find(const std::string& token, std::int64_t now_us) const
{
    if (token.empty()) {
        return std::nullopt;
    }
    // Looking up by digest: the map compares digests, never the secret itself.
    const std::string hash = token_digest(token);
    std::lock_guard lock(mutex_);
    const auto it = by_hash_.find(hash);
    if (it == by_hash_.end() || it->second.expires_us <= now_us) {
        return std::nullopt;
    }
    return it->second;
}

std::optional<SignInSession> SignInSessions::end(const std::string& token)
{
    const std::string hash = token_digest(token);
    std::lock_guard lock(mutex_);
    const auto it = by_hash_.find(hash);
    if (it == by_hash_.end()) {
        return std::nullopt;
    }
    SignInSession s = it->second;
    by_hash_.erase(it);
    return s;
}

void SignInSessions::restore(const SignInSession& session)
{
    std::lock_guard lock(mutex_);
    insert_locked(session);
}

std::size_t SignInSessions::size() const
{
    std::lock_guard lock(mutex_);
    return by_hash_.size();
}

} // namespace clicker::auth
