#pragma once
// A token bucket: a sustained rate with a burst allowance. Not thread-safe;
// its owner serialises access.

#include <algorithm>
#include <chrono>

namespace clicker::net {

class TokenBucket {
public:
    using Clock = std::chrono::steady_clock;

    TokenBucket(double per_second, double burst, Clock::time_point now)
        : per_second_(per_second), burst_(burst), tokens_(burst), last_(now)
    {
    }

    // Takes one token if there is one.
    [[nodiscard]] bool take(Clock::time_point now)
    {
        refill(now);
        if (tokens_ < 1.0) {
            return false;
        }
        tokens_ -= 1.0;
        return true;
    }

    // True once the bucket is full again: its state then says nothing a
    // fresh bucket would not, so it may be dropped.
    [[nodiscard]] bool full(Clock::time_point now)
    {
        refill(now);
        return tokens_ >= burst_;
    }

private:
    void refill(Clock::time_point now)
    {
        if (now > last_) {
            tokens_ = std::min(burst_, tokens_ + std::chrono::duration<double>(now - last_).count() * per_second_);
            last_ = now;
        }
    }

    double per_second_;
    double burst_;
    double tokens_;
    Clock::time_point last_;
};

} // namespace clicker::net
