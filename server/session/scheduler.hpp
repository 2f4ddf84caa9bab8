#pragma once
// Time and timers for session logic, injected, so the same TrainingSession
// runs on the real clock (clicker serve: AsioScheduler, a strand and
// steady_timers) and in virtual time (clicker simulate and the tests:
// VirtualScheduler). Session logic never reads the system clock itself.
//
// Every callback runs serialised (on the session's strand, or on the
// virtual scheduler's single thread). A cancelled timer's callback never runs.

#include "server/session/clock.hpp"

#include <cstdint>
#include <functional>
#include <memory>
#include <utility>

namespace clicker::session {

class Timer {
public:
    virtual ~Timer() = default;
    // Replaces any earlier wait.
    virtual void wait_until(SteadyTime deadline, std::function<void()> fn) = 0;
    virtual void cancel() = 0;

protected:
    Timer() = default;
    Timer(const Timer&) = default;
    Timer& operator=(const Timer&) = default;
};

class Scheduler {
public:
    virtual ~Scheduler() = default;
    [[nodiscard]] virtual SteadyTime now() const = 0;
    // Microseconds since the Unix epoch, read once per session for its TimeLine.
    [[nodiscard]] virtual std::int64_t wall_now_us() const = 0;
    // Runs fn serialised with every other callback; callable from any thread.
    virtual void post(std::function<void()> fn) = 0;
    [[nodiscard]] virtual std::unique_ptr<Timer> make_timer() = 0;
    // Work that runs on another thread (a database write, planning on the
    // pool): take a hold before handing it off, and bring its continuation
    // back with post_held(hold, fn), from any thread. Virtual time never
    // passes a hold, and runs held continuations in the order their holds
    // were taken, whichever thread finished first, so a run is the same every
    // time. The continuation itself must not wait for another hold's. A real
    // clock just posts.
    using Hold = std::uint64_t;
    [[nodiscard]] virtual Hold hold() { return 0; }
    virtual void post_held(Hold, std::function<void()> fn) { post(std::move(fn)); }

protected:
    Scheduler() = default;
    Scheduler(const Scheduler&) = default;
    Scheduler& operator=(const Scheduler&) = default;
};

} // namespace clicker::session
