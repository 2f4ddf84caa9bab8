#include "server/study/params_pool.hpp"

#include <algorithm>
#include <functional>
#include <iterator>
#include <string>

namespace clicker::study {

void ParamsPool::share(std::vector<ResolvedPhase>& phases)
{
    std::lock_guard lock(mutex_);
    for (auto& phase : phases) {
        const std::size_t hash = std::hash<std::string>{}(phase.params().dump());
        bool found = false;
        for (auto [it, end] = by_hash_.equal_range(hash); it != end; ++it) {
            if (auto pooled = it->second.lock(); pooled && *pooled == phase.params()) {
                phase.shared_params = std::move(pooled);
                found = true;
                break;
            }
        }
        if (!found) {
            by_hash_.emplace(hash, phase.shared_params);
        }
    }
    if (by_hash_.size() >= forget_at_) {
        forget_unused();
        forget_at_ = std::max<std::size_t>(256, 2 * by_hash_.size());
    }
}

std::size_t ParamsPool::size()
{
    std::lock_guard lock(mutex_);
    forget_unused();
    return by_hash_.size();
}

void ParamsPool::forget_unused()
{
    for (auto it = by_hash_.begin(); it != by_hash_.end();) {
        it = it->second.expired() ? by_hash_.erase(it) : std::next(it);
    }
}

} // namespace clicker::study
