#include "server/net/participant_rates.hpp"

#include "server/net/limits.hpp"

#include <algorithm>

namespace clicker::net {

ParticipantRate::ParticipantRate(TokenBucket::Clock::time_point now)
    : messages_(limits::ws_messages_per_second, limits::ws_message_burst, now),
      attaches_(limits::ws_attaches_per_second, limits::ws_attach_burst, now)
{
}

bool ParticipantRate::take_message(TokenBucket::Clock::time_point now)
{
    std::lock_guard lock(mutex_);
    return messages_.take(now);
}

std::shared_ptr<ParticipantRate> ParticipantRates::attach(const std::string& participant, Clock::time_point now)
{
    std::lock_guard lock(mutex_);
    // Amortised O(1): a sweep after half as many attaches as there are
    // entries keeps the map within a small factor of the participants
    // connected in the last few seconds.
    if (++attaches_since_sweep_ >= std::max<std::size_t>(256, by_participant_.size() / 2)) {
        sweep_locked(now);
    }
    auto& rate = by_participant_[participant];
    if (!rate) {
        rate = std::make_shared<ParticipantRate>(now);
    }
    std::lock_guard rate_lock(rate->mutex_);
    if (!rate->attaches_.take(now)) {
        return nullptr;
    }
    return rate;
}

void ParticipantRates::sweep_locked(Clock::time_point now)
{
    attaches_since_sweep_ = 0;
    for (auto it = by_participant_.begin(); it != by_participant_.end();) {
        auto& rate = *it->second;
        bool idle = false;
        if (it->second.use_count() == 1) {
            std::lock_guard rate_lock(rate.mutex_);
            idle = rate.messages_.full(now) && rate.attaches_.full(now);
        }
        it = idle ? by_participant_.erase(it) : std::next(it);
    }
}

std::size_t ParticipantRates::size() const
{
    std::lock_guard lock(mutex_);
    return by_participant_.size();
}

} // namespace clicker::net
