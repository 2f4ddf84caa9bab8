#include "server/flow/start_limiter.hpp"

#include <algorithm>

namespace clicker::flow {

double StartLimiter::level(const Bucket& b, std::int64_t now_us) const
{
    const double refilled = static_cast<double>(std::max<std::int64_t>(0, now_us - b.last_us)) /
                            static_cast<double>(limits_.refill_us);
    return std::min(limits_.burst, b.tokens + refilled);
}

void StartLimiter::prune(std::int64_t now_us)
{
    for (auto it = buckets_.begin(); it != buckets_.end();) {
        it = level(it->second, now_us) >= limits_.burst ? buckets_.erase(it) : std::next(it);
    }
}

bool StartLimiter::take(const std::string& address, std::int64_t now_us)
{
    if (address.empty()) {
        return true;
    }
    auto it = buckets_.find(address);
    if (it == buckets_.end()) {
        if (buckets_.size() >= limits_.max_addresses) {
            prune(now_us);
            if (buckets_.size() >= limits_.max_addresses) {
                return false; // more addresses at work at once than a study ever sees
            }
        }
        it = buckets_.emplace(address, Bucket{limits_.burst, now_us}).first;
    }
    Bucket& b = it->second;
    b.tokens = level(b, now_us);
    b.last_us = now_us;
    if (b.tokens < 1.0) {
        return false;
    }
    b.tokens -= 1.0;
    return true;
}

} // namespace clicker::flow
