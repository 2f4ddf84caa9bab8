#pragma once
// The sign-in rate limit: at most `limit` attempts per `window` for one
// (researcher name, client address) pair, counted whether they succeed or
// not, so guessing a password online is slow and a typo costs nothing.

#include <chrono>
#include <cstddef>
#include <deque>
#include <map>
#include <mutex>
#include <string>

namespace clicker::auth {

class SignInLimiter {
public:
    using Clock = std::chrono::steady_clock;

    explicit SignInLimiter(std::size_t limit = 3, Clock::duration window = std::chrono::minutes(1))
        : limit_(limit), window_(window)
    {
    }

    // Records an attempt at `now` and returns true if it is within the limit;
    // a refused attempt is not recorded (it does not extend the lock-out).
    [[nodiscard]] bool allow(const std::string& name, const std::string& address, Clock::time_point now);

private:
    // Bounds memory under a flood of distinct names: idle keys are dropped.
    static constexpr std::size_t max_keys = 10000;

    const std::size_t limit_;
    const Clock::duration window_;
    std::mutex mutex_;
    std::map<std::string, std::deque<Clock::time_point>> attempts_;
};

} // namespace clicker::auth
