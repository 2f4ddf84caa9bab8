#include "server/auth/sign_in_limiter.hpp"

namespace clicker::auth {

bool SignInLimiter::allow(const std::string& name, const std::string& address, Clock::time_point now)
{
    // '\n' cannot occur in a valid name, so the key is unambiguous.
    const std::string key = name + '\n' + address;
    std::lock_guard lock(mutex_);
    if (attempts_.size() >= max_keys) {
        std::erase_if(attempts_,
                      [&](const auto& entry) { return entry.second.empty() || entry.second.back() <= now - window_; });
        if (attempts_.size() >= max_keys && attempts_.find(key) == attempts_.end()) {
            return false; // a flood of fresh keys: fail closed rather than grow
        }
    }
    auto& times = attempts_[key];
    while (!times.empty() && times.front() <= now - window_) {
        times.pop_front();
    }
    if (times.size() >= limit_) {
        return false;
    }
    times.push_back(now);
    return true;
}

} // namespace clicker::auth
