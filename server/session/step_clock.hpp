#pragma once
// Deadline arithmetic of the step loop. Deadlines are absolute: step k+1 is
// due exactly T_k after step k was due, however late any handler ran, so
// lateness never accumulates into drift. A pause freezes the open window:
// the time left is kept and the window continues from the resume.

#include "server/session/clock.hpp"

#include <chrono>

namespace clicker::session {

class StepClock {
public:
    using Duration = std::chrono::steady_clock::duration;

    // Step due at `scheduled` with a window of `interval`.
    void start(SteadyTime scheduled, Duration interval);
    void pause(SteadyTime now);
    void resume(SteadyTime now);
    // The open window closes `left` after `now` instead, if that is sooner
    // (a tutorial step that waited for a press, once the press came).
    void close_sooner(SteadyTime now, Duration left);

    [[nodiscard]] SteadyTime scheduled() const { return scheduled_; }
    // When the open window closes (and the next step is due).
    [[nodiscard]] SteadyTime deadline() const { return deadline_; }
    [[nodiscard]] bool paused() const { return paused_; }
    // Total pause time inside the current window.
    [[nodiscard]] Duration paused_for() const { return paused_total_; }

private:
    SteadyTime scheduled_{};
    SteadyTime deadline_{};
    SteadyTime paused_at_{};
    Duration remaining_{};
    Duration paused_total_{};
    bool paused_ = false;
};

// T in seconds from the speed model, as a steady-clock duration rounded to
// the nearest microsecond (what is stored as interval_ms, exactly).
[[nodiscard]] StepClock::Duration interval_duration(double seconds);

} // namespace clicker::session
