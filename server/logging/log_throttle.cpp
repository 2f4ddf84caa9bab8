#include "server/logging/log_throttle.hpp"

namespace clicker::logging {

void LogThrottle::log(spdlog::level::level_enum level, const std::string& line, Clock::time_point now)
{
    std::int64_t suppressed = 0;
    {
        std::lock_guard lock(mutex_);
        if (now - window_start_ >= interval_) {
            suppressed = suppressed_in_window_;
            window_start_ = now;
            logged_in_window_ = 0;
            suppressed_in_window_ = 0;
        }
        if (logged_in_window_ >= burst_) {
            ++suppressed_in_window_;
            ++suppressed_total_;
            return;
        }
        ++logged_in_window_;
    }
    if (suppressed > 0) {
        spdlog::log(level, "{} ({} similar lines of the previous {} s were not logged)", line, suppressed,
                    std::chrono::duration_cast<std::chrono::seconds>(interval_).count());
        return;
    }
    spdlog::log(level, line);
}

std::int64_t LogThrottle::suppressed_total() const
{
    std::lock_guard lock(mutex_);
    return suppressed_total_;
}

} // namespace clicker::logging
