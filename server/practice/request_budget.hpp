#pragma once
// A token bucket: `rate` requests per second sustained, `burst` at once. One
// per practice phase, so a page (or a script) that floods the practice
// routes gets 429 instead of filling the write queue. Not thread-safe: the
// caller holds its own lock.

#include <cstdint>

namespace clicker::practice {

class RequestBudget {
public:
    RequestBudget(double rate_per_second, double burst);

    // Takes one token at `now_us` (microseconds, any monotonic origin);
    // false when the bucket is empty.
    [[nodiscard]] bool take(std::int64_t now_us);

private:
    double rate_;
    double burst_;
    double tokens_;
    std::int64_t last_us_ = 0;
    bool started_ = false;
};

} // namespace clicker::practice
