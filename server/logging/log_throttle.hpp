#pragma once
// A log line that a flood could repeat thousands of times a second (accept
// errors, refused connections, refused sign-ins): at most `burst` lines per
// `interval`, then one line per interval saying how many were suppressed, so
// an attack cannot fill the disk through the log. Thread-safe.

#include <spdlog/spdlog.h>

#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>

namespace clicker::logging {

class LogThrottle {
public:
    using Clock = std::chrono::steady_clock;

    explicit LogThrottle(int burst = 5, Clock::duration interval = std::chrono::seconds(10))
        : burst_(burst), interval_(interval)
    {
    }

    // Logs `line` at `level` unless this interval's lines are used up.
    void log(spdlog::level::level_enum level, const std::string& line, Clock::time_point now = Clock::now());

    // Lines not logged since the start (for tests and /healthz).
    [[nodiscard]] std::int64_t suppressed_total() const;

private:
    const int burst_;
    const Clock::duration interval_;
    mutable std::mutex mutex_;
    Clock::time_point window_start_{};
    int logged_in_window_ = 0;
    std::int64_t suppressed_in_window_ = 0;
    std::int64_t suppressed_total_ = 0;
};

} // namespace clicker::logging
