#include "server/session/step_clock.hpp"

#include <algorithm>
#include <cmath>

namespace clicker::session {

void StepClock::start(SteadyTime scheduled, Duration interval)
{
    scheduled_ = scheduled;
    deadline_ = scheduled + interval;
    paused_ = false;
    paused_total_ = Duration::zero();
}

void StepClock::pause(SteadyTime now)
{
    if (paused_) {
        return;
    }
    paused_ = true;
    paused_at_ = now;
    remaining_ = deadline_ > now ? deadline_ - now : Duration::zero();
}

void StepClock::resume(SteadyTime now)
{
    if (!paused_) {
        return;
    }
    paused_ = false;
    paused_total_ += now - paused_at_;
    deadline_ = now + remaining_;
}

void StepClock::close_sooner(SteadyTime now, Duration left)
{
    if (paused_) {
        remaining_ = std::min(remaining_, left);
    } else {
        deadline_ = std::min(deadline_, now + left);
    }
}

StepClock::Duration interval_duration(double seconds)
{
    return std::chrono::duration_cast<StepClock::Duration>(
        std::chrono::microseconds(static_cast<std::int64_t>(std::llround(seconds * 1e6))));
}

} // namespace clicker::session
