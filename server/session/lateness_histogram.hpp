#pragma once
// How late steps are sent relative to their absolute deadlines, across all
// sessions of the process, for the health report and /metrics. Lock-free:
// every step adds one sample from its session's strand.
//
// Two views of the same samples: the coarse buckets (bounds_us, what
// Prometheus gets as a histogram) and fine log-linear ones, as in
// HdrHistogram, from which p50 ... p99.9 are read rather than bounded by a
// coarse bucket. Fine buckets: exact below 16 us; above, each power of two
// [2^k, 2^(k+1)) is split into 16 equal parts, so a bucket's upper bound is at
// most 6.25% above any sample in it; up to 2^25 us (33.5 s), then one open
// bucket.

#include <nlohmann/json.hpp>

#include <array>
#include <atomic>
#include <cstdint>
#include <utility>
#include <vector>

namespace clicker::session {

class LatenessHistogram {
public:
    // Upper bounds of the coarse buckets in microseconds; the last bucket is open.
    static constexpr std::array<std::int64_t, 9> bounds_us{100, 250, 500, 1000, 2000, 5000, 10000, 20000, 50000};
    static constexpr int sub_buckets = 16;
    static constexpr int octaves = 21; // 2^4 .. 2^25 us
    static constexpr std::size_t fine_buckets = sub_buckets + static_cast<std::size_t>(octaves) * sub_buckets;

    void add(std::int64_t lateness_us);
    // {"count", "sum_us", "max_us", "buckets": [{"le_us", "count"}, ..., {"le_us": null, "count"}],
    //  "fine": {"counts": [[le_us, count], ...] (non-empty buckets), "open": count},
    //  "p50_us", "p90_us", "p99_us", "p999_us"} (upper bounds of fine buckets, at most max_us)
    [[nodiscard]] nlohmann::json to_json() const;

    // The fine bucket of a sample, and the largest sample it holds.
    [[nodiscard]] static std::size_t fine_index(std::int64_t lateness_us);
    [[nodiscard]] static std::int64_t fine_upper_us(std::size_t index);
    // The q-quantile (0 < q <= 1) of (upper bound, count) pairs in increasing
    // order: the upper bound of the bucket holding the ceil(q n)-th sample;
    // `open_count` samples above the last bound answer `open_value`. 0 if empty.
    [[nodiscard]] static std::int64_t quantile_us(const std::vector<std::pair<std::int64_t, std::int64_t>>& counts,
                                                  std::int64_t open_count, std::int64_t open_value, double q);

private:
    std::array<std::atomic<std::int64_t>, bounds_us.size() + 1> counts_{};
    std::array<std::atomic<std::int64_t>, fine_buckets + 1> fine_{}; // the last: open
    std::atomic<std::int64_t> count_{0};
    std::atomic<std::int64_t> sum_us_{0}; // for /metrics (a Prometheus histogram has a sum)
    std::atomic<std::int64_t> max_us_{0};
};

} // namespace clicker::session
