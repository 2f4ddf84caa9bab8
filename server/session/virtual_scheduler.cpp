#include "server/session/virtual_scheduler.hpp"

#include "server/storage/spin_wait.hpp"

namespace clicker::session {

class VirtualTimer final : public Timer {
public:
    explicit VirtualTimer(VirtualScheduler& s) : scheduler_(s) {}
    ~VirtualTimer() override { cancel(); }
    VirtualTimer(const VirtualTimer&) = delete;
    VirtualTimer& operator=(const VirtualTimer&) = delete;

    void wait_until(SteadyTime deadline, std::function<void()> fn) override
    {
        cancel();
        id_ = scheduler_.add_timer(deadline, std::move(fn));
    }
    void cancel() override
    {
        if (id_ != 0) {
            scheduler_.remove_timer(id_);
            id_ = 0;
        }
    }

private:
    VirtualScheduler& scheduler_;
    std::uint64_t id_ = 0;
};

VirtualScheduler::VirtualScheduler(SteadyTime start, std::int64_t wall_start_us)
    : now_(start), start_(start), wall_start_us_(wall_start_us)
{
}

VirtualScheduler::~VirtualScheduler()
{
    // Callbacks may own sessions whose timers unregister here as they are
    // destroyed: take everything out first, destroy it outside the lock.
    std::map<Key, std::function<void()>> timers;
    std::deque<std::function<void()>> posted;
    std::map<Hold, std::function<void()>> held;
    {
        const std::lock_guard lock(mutex_);
        destroying_ = true;
        timers.swap(timers_);
        posted.swap(posted_);
        held.swap(held_);
        timer_keys_.clear();
    }
}

SteadyTime VirtualScheduler::now() const
{
    const std::lock_guard lock(mutex_);
    return now_;
}

std::int64_t VirtualScheduler::wall_now_us() const
{
    const std::lock_guard lock(mutex_);
    return wall_start_us_ + std::chrono::duration_cast<std::chrono::microseconds>(now_ - start_).count();
}

void VirtualScheduler::post(std::function<void()> fn)
{
    // Notified under the lock: once run() sees the work it may return and the
    // scheduler may be destroyed, so nothing here may touch it after unlocking.
    const std::lock_guard lock(mutex_);
    if (destroying_) {
        return;
    }
    posted_.push_back(std::move(fn));
    changed_.notify_all();
}

std::unique_ptr<Timer> VirtualScheduler::make_timer() { return std::make_unique<VirtualTimer>(*this); }

VirtualScheduler::Hold VirtualScheduler::hold()
{
    const std::lock_guard lock(mutex_);
    const Hold h = next_hold_++;
    held_.emplace(h, nullptr);
    missing_.fetch_add(1, std::memory_order_relaxed);
    return h;
}

void VirtualScheduler::post_held(Hold hold, std::function<void()> fn)
{
    // Notified under the lock, as post().
    const std::lock_guard lock(mutex_);
    if (destroying_) {
        return;
    }
    const auto it = held_.find(hold);
    if (it == held_.end() || it->second) {
        posted_.push_back(std::move(fn)); // not a hold of ours: an ordinary post
    } else {
        it->second = std::move(fn);
        missing_.fetch_sub(1, std::memory_order_release);
    }
    changed_.notify_all();
}

void VirtualScheduler::set_drain(std::function<void()> drain)
{
    const std::lock_guard lock(mutex_);
    drain_ = std::move(drain);
}

std::uint64_t VirtualScheduler::add_timer(SteadyTime deadline, std::function<void()> fn)
{
    const std::lock_guard lock(mutex_);
    if (destroying_) {
        return 0;
    }
    const std::uint64_t id = next_id_++;
    const Key key{deadline, id};
    timers_.emplace(key, std::move(fn));
    timer_keys_.emplace(id, key);
    return id;
}

void VirtualScheduler::remove_timer(std::uint64_t id)
{
    const std::lock_guard lock(mutex_);
    if (destroying_) {
        return;
    }
    const auto it = timer_keys_.find(id);
    if (it != timer_keys_.end()) {
        timers_.erase(it->second);
        timer_keys_.erase(it);
    }
}

bool VirtualScheduler::admit_held(std::unique_lock<std::mutex>& lock)
{
    if (held_.empty()) {
        return false;
    }
    // All of them, or none: which ones are back by now depends on the other
    // threads' timing, the full set does not.
    const auto all_back = [this] { return missing_.load(std::memory_order_acquire) == 0; };
    if (!all_back() && posted_.empty()) {
        // The other thread is usually microseconds from done (storage/spin_wait.hpp).
        lock.unlock();
        storage::spin_until(all_back, std::chrono::microseconds(500));
        lock.lock();
    }
    changed_.wait(lock, [&] { return all_back() || !posted_.empty(); });
    if (!all_back()) {
        return true; // an ordinary post came first: run it, then wait again
    }
    for (auto& [hold, fn] : held_) {
        posted_.push_back(std::move(fn));
    }
    held_.clear();
    return true;
}

bool VirtualScheduler::run_one_posted(std::unique_lock<std::mutex>& lock)
{
    if (posted_.empty()) {
        return false;
    }
    auto fn = std::move(posted_.front());
    posted_.pop_front();
    lock.unlock();
    fn();
    lock.lock();
    return true;
}

std::size_t VirtualScheduler::run(SteadyTime until)
{
    std::size_t count = 0;
    std::unique_lock lock(mutex_);
    for (;;) {
        if (run_one_posted(lock)) {
            ++count;
            continue;
        }
        if (admit_held(lock)) {
            continue;
        }
        if (timers_.empty() || std::get<0>(timers_.begin()->first) > until) {
            if (drain_) {
                lock.unlock();
                drain_();
                lock.lock();
                if (!posted_.empty() || !held_.empty()) {
                    continue; // the drained work answered something after all
                }
            }
            return count;
        }
        auto node = timers_.extract(timers_.begin());
        timer_keys_.erase(std::get<1>(node.key()));
        if (std::get<0>(node.key()) > now_) {
            now_ = std::get<0>(node.key());
        }
        lock.unlock();
        node.mapped()();
        lock.lock();
        ++count;
    }
}

std::size_t VirtualScheduler::run_ready() { return run(now()); }

std::size_t VirtualScheduler::advance_to(SteadyTime t)
{
    const std::size_t count = run(t);
    const std::lock_guard lock(mutex_);
    if (t > now_) {
        now_ = t;
    }
    return count;
}

} // namespace clicker::session
