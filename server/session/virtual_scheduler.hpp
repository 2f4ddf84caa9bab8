#pragma once
// Virtual time for clicker simulate and the tests: timers fire in deadline
// order (ties in the order they were set) the moment nothing else is left
// to run, so a 10-minute block runs in milliseconds and every run is the
// same. Time never passes work that is on hold (a database write or a plan
// being computed on another thread): once nothing is posted, run() waits
// until every held continuation is back, then runs them in hold order. So
// the other threads work alongside the scheduler, and their timing never
// changes what runs when.
//
// One thread calls run(); post() and post_held() may be called from any thread.

#include "server/session/scheduler.hpp"

#include <atomic>
#include <condition_variable>
#include <deque>
#include <map>
#include <mutex>
#include <tuple>

namespace clicker::session {

class VirtualScheduler final : public Scheduler {
public:
    explicit VirtualScheduler(SteadyTime start = SteadyTime{} + std::chrono::hours(1),
                              std::int64_t wall_start_us = 1'700'000'000'000'000);

    // Drops what is still scheduled (a session ended mid-block simply stops).
    ~VirtualScheduler() override;
    VirtualScheduler(const VirtualScheduler&) = delete;
    VirtualScheduler& operator=(const VirtualScheduler&) = delete;

    [[nodiscard]] SteadyTime now() const override;
    [[nodiscard]] std::int64_t wall_now_us() const override;
    void post(std::function<void()> fn) override;
    [[nodiscard]] std::unique_ptr<Timer> make_timer() override;
    [[nodiscard]] Hold hold() override;
    void post_held(Hold hold, std::function<void()> fn) override;

    // Called before run() returns, so that work nobody waits for (a
    // simulation's rows of record, on the writer thread) is done too by then.
    // Set before run().
    void set_drain(std::function<void()> drain);

    // Runs until nothing is posted, held or waiting, or until virtual time
    // would pass `until`. Returns the number of callbacks run.
    std::size_t run(SteadyTime until = SteadyTime::max());
    // Runs what is due now (posted work, timers at or before now()), never
    // advancing time: for a test that injects a message at this instant.
    std::size_t run_ready();
    // Moves time forward to t (firing the timers due on the way).
    std::size_t advance_to(SteadyTime t);

private:
    friend class VirtualTimer;
    using Key = std::tuple<SteadyTime, std::uint64_t>;
    std::uint64_t add_timer(SteadyTime deadline, std::function<void()> fn);
    void remove_timer(std::uint64_t id);
    bool run_one_posted(std::unique_lock<std::mutex>& lock);
    bool admit_held(std::unique_lock<std::mutex>& lock);

    mutable std::mutex mutex_;
    std::condition_variable changed_;
    SteadyTime now_;
    SteadyTime start_;
    std::int64_t wall_start_us_;
    std::deque<std::function<void()>> posted_;
    std::map<Key, std::function<void()>> timers_;
    std::map<std::uint64_t, Key> timer_keys_;
    std::map<Hold, std::function<void()>> held_; // empty function: not back yet
    // Holds not back yet; changed under mutex_, also read while spinning unlocked.
    std::atomic<std::size_t> missing_{0};
    Hold next_hold_ = 1;
    std::function<void()> drain_;
    std::uint64_t next_id_ = 1;
    bool destroying_ = false;
};

} // namespace clicker::session
