#include "server/auth/hash_queue.hpp"

namespace clicker::auth {

HashQueue::~HashQueue() { stop(); }

void HashQueue::start(std::function<void()> tick, std::chrono::milliseconds tick_every)
{
    std::lock_guard lock(mutex_);
    if (!thread_.joinable() && !stopping_) {
        thread_ = std::thread([this, tick = std::move(tick), tick_every] { run(tick, tick_every); });
    }
}

void HashQueue::stop()
{
    {
        std::lock_guard lock(mutex_);
        stopping_ = true;
        queue_.clear();
    }
    wake_.notify_all();
    if (thread_.joinable()) {
        thread_.join();
    }
}

bool HashQueue::submit(const std::string& key, std::function<void()> work)
{
    {
        std::lock_guard lock(mutex_);
        if (stopping_ || !thread_.joinable() || queue_.size() >= capacity_ || keys_.count(key) > 0) {
            return false;
        }
        keys_.insert(key);
        queue_.emplace_back(key, std::move(work));
    }
    wake_.notify_one();
    return true;
}

void HashQueue::run(std::function<void()> tick, std::chrono::milliseconds tick_every)
{
    auto next_tick = std::chrono::steady_clock::now() + tick_every;
    std::unique_lock lock(mutex_);
    while (!stopping_) {
        if (tick && std::chrono::steady_clock::now() >= next_tick) {
            lock.unlock();
            tick();
            lock.lock();
            next_tick = std::chrono::steady_clock::now() + tick_every;
            continue;
        }
        if (queue_.empty()) {
            wake_.wait_until(lock, next_tick);
            continue;
        }
        auto [key, work] = std::move(queue_.front());
        queue_.pop_front();
        // The key is free once its check starts: the check answers the
        // client, whose next attempt must not find it still taken.
        keys_.erase(key);
        lock.unlock();
        try {
            work();
        } catch (...) {
            // The work answers its own errors; nothing may end this thread.
        }
        lock.lock();
    }
}

} // namespace clicker::auth
