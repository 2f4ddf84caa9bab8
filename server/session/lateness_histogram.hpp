#pragma once
// How late steps are sent relative to their absolute deadlines, across all
// sessions of the process, for /healthz. Lock-free: every step adds one
// sample from its session's strand.

#include <nlohmann/json.hpp>

#include <array>
#include <atomic>
#include <cstdint>

namespace clicker::session {

class LatenessHistogram {
public:
    // Upper bounds of the buckets in microseconds; the last bucket is open.
    static constexpr std::array<std::int64_t, 9> bounds_us{100, 250, 500, 1000, 2000, 5000, 10000, 20000, 50000};

    void add(std::int64_t lateness_us);
    // {"count", "sum_us", "max_us", "buckets": [{"le_us", "count"}, ..., {"le_us": null, "count"}]}
    [[nodiscard]] nlohmann::json to_json() const;

private:
    std::array<std::atomic<std::int64_t>, bounds_us.size() + 1> counts_{};
    std::atomic<std::int64_t> count_{0};
    std::atomic<std::int64_t> sum_us_{0}; // for /metrics (a Prometheus histogram has a sum)
    std::atomic<std::int64_t> max_us_{0};
};

} // namespace clicker::session
