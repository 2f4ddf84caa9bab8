#include "server/session/session_registry.hpp"

namespace clicker::session {

std::shared_ptr<TrainingSession>
SessionRegistry::find_or_create(const std::string& key, const std::function<std::shared_ptr<TrainingSession>()>& make)
{
    const std::lock_guard lock(mutex_);
    auto& slot = sessions_[key];
    if (!slot) {
        slot = make();
    }
    return slot;
}

void SessionRegistry::remove(const std::string& key, const TrainingSession* session)
{
    const std::lock_guard lock(mutex_);
    const auto it = sessions_.find(key);
    if (it != sessions_.end() && it->second.get() == session) {
        sessions_.erase(it);
    }
}

std::vector<std::shared_ptr<TrainingSession>> SessionRegistry::of_participant(const std::string& participant_id) const
{
    const std::lock_guard lock(mutex_);
    std::vector<std::shared_ptr<TrainingSession>> out;
    const std::string prefix = participant_id + "/";
    for (auto it = sessions_.lower_bound(prefix); it != sessions_.end() && it->first.rfind(prefix, 0) == 0; ++it) {
        out.push_back(it->second);
    }
    return out;
}

std::size_t SessionRegistry::size() const
{
    const std::lock_guard lock(mutex_);
    return sessions_.size();
}

} // namespace clicker::session
