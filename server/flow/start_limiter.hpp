#pragma once
// How many new participants one address may create: a token bucket per
// address (`burst` at once, then one every `refill`), so a script that
// floods POST /api/participants from one machine is refused (429) after a
// bounded number while everyone else starts normally. Resumes (a cookie, or
// the same panel submission) never count. At most `max_addresses` buckets
// are kept: when full, buckets that have refilled completely (they hold no
// information) are dropped first. An empty address (clicker simulate's
// in-process pages have none) is not counted. Not thread-safe: the flow
// engine holds its lock.

#include <cstddef>
#include <cstdint>
#include <string>
#include <unordered_map>

namespace clicker::flow {

struct StartLimits {
    double burst = 30;                       // new participants at once
    std::int64_t refill_us = 10'000'000;     // then one more every 10 s
    std::size_t max_addresses = 100'000;
};

class StartLimiter {
public:
    explicit StartLimiter(StartLimits limits = {}) : limits_(limits) {}

    // Takes one start for `address` at `now_us`; false: refuse it.
    [[nodiscard]] bool take(const std::string& address, std::int64_t now_us);
    [[nodiscard]] std::size_t addresses() const { return buckets_.size(); }

private:
    struct Bucket {
        double tokens = 0;
        std::int64_t last_us = 0;
    };
    [[nodiscard]] double level(const Bucket& b, std::int64_t now_us) const;
    void prune(std::int64_t now_us);

    StartLimits limits_;
    std::unordered_map<std::string, Bucket> buckets_;
};

} // namespace clicker::flow
