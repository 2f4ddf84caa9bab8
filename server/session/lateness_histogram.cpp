#include "server/session/lateness_histogram.hpp"

#include <algorithm>

namespace clicker::session {

void LatenessHistogram::add(std::int64_t lateness_us)
{
    lateness_us = std::max<std::int64_t>(lateness_us, 0);
    const auto it = std::lower_bound(bounds_us.begin(), bounds_us.end(), lateness_us);
    counts_[static_cast<std::size_t>(it - bounds_us.begin())].fetch_add(1, std::memory_order_relaxed);
    count_.fetch_add(1, std::memory_order_relaxed);
    sum_us_.fetch_add(lateness_us, std::memory_order_relaxed);
    std::int64_t seen = max_us_.load(std::memory_order_relaxed);
    while (lateness_us > seen && !max_us_.compare_exchange_weak(seen, lateness_us, std::memory_order_relaxed)) {
    }
}

nlohmann::json LatenessHistogram::to_json() const
{
    nlohmann::json buckets = nlohmann::json::array();
    for (std::size_t i = 0; i < counts_.size(); ++i) {
        buckets.push_back({{"le_us", i < bounds_us.size() ? nlohmann::json(bounds_us[i]) : nlohmann::json(nullptr)},
                           {"count", counts_[i].load(std::memory_order_relaxed)}});
    }
    return {{"count", count_.load(std::memory_order_relaxed)},
            {"sum_us", sum_us_.load(std::memory_order_relaxed)},
            {"max_us", max_us_.load(std::memory_order_relaxed)},
            {"buckets", buckets}};
}

} // namespace clicker::session
