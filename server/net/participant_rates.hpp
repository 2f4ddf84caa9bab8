#pragma once
// The WebSocket rate limits of each participant, shared by every connection
// of theirs, so reconnecting does not refill them: a bucket for messages
// (limits::ws_messages_per_second) and one for new connections
// (limits::ws_attaches_per_second, the page's own reconnect back-off).
// Entries are dropped once no connection holds them and their buckets are
// full again (a dropped entry and a fresh one are then the same), so memory
// follows the live participants. Thread-safe.

#include "server/net/token_bucket.hpp"

#include <cstddef>
#include <map>
#include <memory>
#include <mutex>
#include <string>

namespace clicker::net {

class ParticipantRate {
public:
    explicit ParticipantRate(TokenBucket::Clock::time_point now);
    // One message of this participant's connections.
    [[nodiscard]] bool take_message(TokenBucket::Clock::time_point now);

private:
    friend class ParticipantRates;
    std::mutex mutex_;
    TokenBucket messages_;
    TokenBucket attaches_;
};

class ParticipantRates {
public:
    using Clock = TokenBucket::Clock;

    // A new connection of `participant`: its shared rate, or null when it
    // reconnects faster than the page's back-off allows.
    [[nodiscard]] std::shared_ptr<ParticipantRate> attach(const std::string& participant, Clock::time_point now);

    [[nodiscard]] std::size_t size() const;

private:
    void sweep_locked(Clock::time_point now);

    mutable std::mutex mutex_;
    std::map<std::string, std::shared_ptr<ParticipantRate>> by_participant_;
    std::size_t attaches_since_sweep_ = 0;
};

} // namespace clicker::net
