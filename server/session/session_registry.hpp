#pragma once
// The live training sessions of this process, by (participant, phase,
// attempt), so a reconnect within the grace period finds its session
// (same learner, same environment state, same step index). Thread-safe.

#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace clicker::session {

class TrainingSession;

class SessionRegistry {
public:
    // The live session under `key`, or a new one from `make` (then registered).
    [[nodiscard]] std::shared_ptr<TrainingSession>
    find_or_create(const std::string& key, const std::function<std::shared_ptr<TrainingSession>()>& make);
    // Forgets `key` if it still names `session` (an ended or abandoned block).
    void remove(const std::string& key, const TrainingSession* session);
    // The live sessions of one participant (keys "<participant id>/...").
    [[nodiscard]] std::vector<std::shared_ptr<TrainingSession>> of_participant(const std::string& participant_id) const;
    [[nodiscard]] std::size_t size() const;

private:
    mutable std::mutex mutex_;
    std::map<std::string, std::shared_ptr<TrainingSession>> sessions_;
};

} // namespace clicker::session
