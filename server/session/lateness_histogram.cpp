#include "server/session/lateness_histogram.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

namespace clicker::session {

std::size_t LatenessHistogram::fine_index(std::int64_t lateness_us)
{
    const auto v = static_cast<std::uint64_t>(std::max<std::int64_t>(lateness_us, 0));
    if (v < sub_buckets) {
        return static_cast<std::size_t>(v);
    }
    const int k = std::bit_width(v) - 1; // 2^k <= v < 2^(k+1), k >= 4
    const int octave = k - 4;
    if (octave >= octaves) {
        return fine_buckets; // open
    }
    const auto sub = static_cast<std::size_t>((v >> octave) - sub_buckets); // 0 .. 15
    return sub_buckets + static_cast<std::size_t>(octave) * sub_buckets + sub;
}

std::int64_t LatenessHistogram::fine_upper_us(std::size_t index)
{
    if (index < sub_buckets) {
        return static_cast<std::int64_t>(index);
    }
    const std::size_t octave = (index - sub_buckets) / sub_buckets;
    const std::size_t sub = (index - sub_buckets) % sub_buckets;
    const std::int64_t lower = static_cast<std::int64_t>(sub_buckets + sub) << octave;
    return lower + (std::int64_t{1} << octave) - 1;
}

std::int64_t LatenessHistogram::quantile_us(const std::vector<std::pair<std::int64_t, std::int64_t>>& counts,
                                            std::int64_t open_count, std::int64_t open_value, double q)
{
    std::int64_t total = open_count;
    for (const auto& [le, n] : counts) {
        total += n;
    }
    if (total <= 0) {
        return 0;
    }
    const auto rank = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(q * static_cast<double>(total))));
    std::int64_t seen = 0;
    for (const auto& [le, n] : counts) {
        seen += n;
        if (seen >= rank) {
            return le;
        }
    }
    return open_value;
}

void LatenessHistogram::add(std::int64_t lateness_us)
{
    lateness_us = std::max<std::int64_t>(lateness_us, 0);
    const auto it = std::lower_bound(bounds_us.begin(), bounds_us.end(), lateness_us);
    counts_[static_cast<std::size_t>(it - bounds_us.begin())].fetch_add(1, std::memory_order_relaxed);
    fine_[fine_index(lateness_us)].fetch_add(1, std::memory_order_relaxed);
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
    const std::int64_t max_us = max_us_.load(std::memory_order_relaxed);
    std::vector<std::pair<std::int64_t, std::int64_t>> fine;
    nlohmann::json fine_json = nlohmann::json::array();
    for (std::size_t i = 0; i < fine_buckets; ++i) {
        if (const std::int64_t n = fine_[i].load(std::memory_order_relaxed); n > 0) {
            fine.emplace_back(fine_upper_us(i), n);
            fine_json.push_back({fine_upper_us(i), n});
        }
    }
    const std::int64_t open = fine_[fine_buckets].load(std::memory_order_relaxed);
    // A bucket's bound may lie above the largest sample; the largest is exact.
    const auto q = [&](double p) { return std::min(quantile_us(fine, open, max_us, p), max_us); };
    return {{"count", count_.load(std::memory_order_relaxed)},
            {"sum_us", sum_us_.load(std::memory_order_relaxed)},
            {"max_us", max_us},
            {"buckets", buckets},
            {"fine", {{"counts", fine_json}, {"open", open}}},
            {"p50_us", q(0.50)},
            {"p90_us", q(0.90)},
            {"p99_us", q(0.99)},
            {"p999_us", q(0.999)}};
}

} // namespace clicker::session
