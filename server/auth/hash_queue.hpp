#pragma once
// Password checks (Argon2id, 0.1-0.3 s of a core and 64 MiB each) on their
// own thread with a small bounded queue holding at most one waiting check per
// client address: a flood from one address holds one place (and the check
// running), and a flood from many
// is refused at once (503) rather than queued for seconds, so a real
// sign-in never waits behind more than `capacity` checks. The thread also
// runs `tick` every `tick_every` (the sign-in refusal summary). Thread-safe.

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <functional>
#include <mutex>
#include <set>
#include <string>
#include <thread>

namespace clicker::auth {

class HashQueue {
public:
    explicit HashQueue(std::size_t capacity = 4) : capacity_(capacity) {}
    ~HashQueue();
    HashQueue(const HashQueue&) = delete;
    HashQueue& operator=(const HashQueue&) = delete;

    void start(std::function<void()> tick = {}, std::chrono::milliseconds tick_every = std::chrono::seconds(5));
    // Lets a running check finish, drops the queued ones (their callers'
    // answers are dropped with them: the server is stopping), joins.
    void stop();

    // Queues `work` for `key` (the client address); false when the queue is
    // full, `key` already has a check waiting, or it is stopped.
    [[nodiscard]] bool submit(const std::string& key, std::function<void()> work);

private:
    void run(std::function<void()> tick, std::chrono::milliseconds tick_every);

    const std::size_t capacity_;
    std::mutex mutex_;
    std::condition_variable wake_;
    std::deque<std::pair<std::string, std::function<void()>>> queue_;
    std::set<std::string> keys_; // waiting
    bool stopping_ = false;
    std::thread thread_;
};

} // namespace clicker::auth
