#pragma once
// The agent of a Cleanup training block: the learner the block names (goal-
// directed SABL over the environment's task hypotheses, or a scripted
// policy) and the environment state it acts in. Deterministic: the same
// block, seed and credited feedback give the same actions and beliefs, which
// is what lets a session be rebuilt by replaying its stored steps.

#include "learner/cleanup/cleanup_world.hpp"
#include "learner/cleanup/goal_task.hpp"
#include "learner/cleanup/layout_json.hpp"
#include "learner/planning/environment_plans.hpp"
#include "learner/sabl/goal_sabl.hpp"
#include "server/training/block_spec.hpp"

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace clicker::training {

struct Choice {
    learner::ActionId action = 0;
    double entropy = 0.0;           // normalised, in the state where the action is chosen
    std::size_t num_applicable = 0; // |A(s)|, the entropy's log base
    Eigen::VectorXd distribution;   // P(a | s, F) over all actions
};

class CleanupAgent {
public:
    // `plans` must cover environment.task_hypotheses (in that order) for
    // goal_sabl; it may be null for scripted. Throws std::invalid_argument
    // for a block a live session cannot run (check_block reports those first).
    CleanupAgent(const BlockSpec& spec, const learner::cleanup::Environment& environment,
                 std::shared_ptr<const learner::planning::EnvironmentPlans> plans, std::uint64_t seed);

    // The learner's action in the current state, with its uncertainty.
    [[nodiscard]] Choice choose();
    // Takes the action: the environment moves on.
    void apply(learner::ActionId action);
    // The window's credited value for the last applied action.
    void credit(learner::Feedback feedback);

    [[nodiscard]] const learner::cleanup::Positions& positions() const { return positions_; }
    // A compact encoding of the state: its id in the state space, or the positions' JSON.
    [[nodiscard]] std::string state_key() const;
    [[nodiscard]] bool at_target_goal() const;
    // The learner's most likely task is the target task (goal_sabl only).
    [[nodiscard]] bool learned() const;
    // P(t | F) by task name (goal_sabl), or null.
    [[nodiscard]] nlohmann::json beliefs() const;
    [[nodiscard]] const std::string& target_task_name() const { return target_name_; }
    [[nodiscard]] const learner::cleanup::CleanupWorld& world() const { return world_; }
    [[nodiscard]] std::int64_t steps_taken() const { return steps_; }

private:
    BlockSpec spec_;
    learner::cleanup::CleanupWorld world_;
    std::shared_ptr<const learner::planning::EnvironmentPlans> plans_;
    std::unique_ptr<learner::sabl::GoalSabl> sabl_;
    std::vector<learner::ActionId> script_;
    std::optional<learner::cleanup::GoalTask> target_;
    std::string target_name_;
    std::optional<std::size_t> target_index_;
    learner::cleanup::Positions positions_;
    learner::StateId state_ = 0;
    learner::StateId previous_state_ = 0;
    learner::ActionId last_action_ = 0;
    std::int64_t steps_ = 0;
};

} // namespace clicker::training
