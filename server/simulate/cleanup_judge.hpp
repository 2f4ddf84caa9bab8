#pragma once
// What a simulated human sees in a Cleanup block: the state the page drew
// (the protocol's positions JSON) and the action the dog took, judged
// against the task the participant was asked to teach with the exact
// planner (an action is right if it is one of the shortest-path actions).
// Shares the read-only plans every session of the environment uses.

#include "learner/cleanup/layout.hpp"
#include "learner/core/types.hpp"
#include "learner/planning/environment_plans.hpp"

#include <nlohmann/json.hpp>

#include <memory>
#include <optional>
#include <string>

namespace clicker::simulate {

// The page's positions JSON ({"agent": {"x", "y", "direction"}, "blocks": [{"x", "y"}]}), or nullopt.
[[nodiscard]] std::optional<learner::cleanup::Positions> parse_positions(const nlohmann::json& state);

class CleanupJudge {
public:
    // Throws std::invalid_argument if `target_task` is not one of the plans' tasks.
    CleanupJudge(std::shared_ptr<const learner::planning::EnvironmentPlans> plans, const std::string& target_task);

    // The state's id, or nullopt if the positions are not a state of this environment.
    [[nodiscard]] std::optional<learner::StateId> state_of(const learner::cleanup::Positions& p) const;
    // Action a (a Cleanup action id) is optimal for the target task in s.
    [[nodiscard]] bool is_right(learner::StateId s, learner::ActionId a) const;
    [[nodiscard]] bool at_goal(learner::StateId s) const;

private:
    std::shared_ptr<const learner::planning::EnvironmentPlans> plans_;
    std::size_t task_ = 0;
};

} // namespace clicker::simulate
