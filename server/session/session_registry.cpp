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

std::size_t SessionRegistry::size() const
{
    const std::lock_guard lock(mutex_);
    return sessions_.size();
}

} // namespace clicker::session
