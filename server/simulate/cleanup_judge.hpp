#pragma once
// What a simulated human sees in a Cleanup block: the state the page drew
// (the protocol's positions JSON) and the action the dog took, judged
// against the task the participant was asked to teach with the exact
// planner (an action is right if it is one of the shortest-path actions).
// Shares the read-only plans every session of the environment uses.

#include "server/simulate/block_judge.hpp"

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

class CleanupJudge final : public BlockJudge {
public:
    // Throws std::invalid_argument if `target_task` is not one of the plans' tasks.
    CleanupJudge(std::shared_ptr<const learner::planning::EnvironmentPlans> plans, const std::string& target_task);

    // The state's id, or nullopt if the positions are not a state of this environment.
    [[nodiscard]] std::optional<learner::StateId> state_of(const learner::cleanup::Positions& p) const;
    // Action a (a Cleanup action id) is optimal for the target task in s.
    [[nodiscard]] bool is_right(learner::StateId s, learner::ActionId a) const;
    [[nodiscard]] bool at_goal(learner::StateId s) const;

    // BlockJudge: the positions JSON; every action is judged; the finish
    // rule counts the steps that end at the target task's goal.
    [[nodiscard]] std::optional<learner::StateId> shown_state(const nlohmann::json& state) const override;
    [[nodiscard]] std::optional<learner::ActionId> action_of(const std::string& name) const override;
    [[nodiscard]] std::string action_name(learner::ActionId a) const override;
    [[nodiscard]] std::optional<bool> judge(learner::StateId s, learner::ActionId a) const override
    {
        return is_right(s, a);
    }
    [[nodiscard]] int progress(int so_far, const JudgedStep& step) const override;

private:
    std::shared_ptr<const learner::planning::EnvironmentPlans> plans_;
    std::size_t task_ = 0;
};

} // namespace clicker::simulate
