#pragma once
// The session's notion of time, injected so the same session code can run on
// the real clock (clicker serve) or a virtual one (clicker simulate). Session
// logic never reads the system clock directly.

#include <chrono>
#include <cstdint>
#include <functional>

namespace clicker::session {

using SteadyTime = std::chrono::steady_clock::time_point;

struct ClockSource {
    // Monotonic time for deadlines.
    std::function<SteadyTime()> steady_now;
    // Microseconds since the Unix epoch, for the record.
    std::function<std::int64_t()> wall_now_us;
};

[[nodiscard]] ClockSource steady_clock_source();

// A time line that never jumps: the wall clock at its creation plus steady
// time since then, in microseconds since the Unix epoch. Every stored server
// time of a session is on its time line, so differences are exact intervals.
class TimeLine {
public:
    explicit TimeLine(const ClockSource& clock)
        : steady_origin_(clock.steady_now()), wall_origin_us_(clock.wall_now_us())
    {
    }

    [[nodiscard]] std::int64_t to_us(SteadyTime t) const
    {
        return wall_origin_us_ +
               std::chrono::duration_cast<std::chrono::microseconds>(t - steady_origin_).count();
    }

    [[nodiscard]] SteadyTime origin() const { return steady_origin_; }

private:
    SteadyTime steady_origin_;
    std::int64_t wall_origin_us_;
};

} // namespace clicker::session
