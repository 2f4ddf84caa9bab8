#pragma once
// The agent of a Cleanup training block: the learner the block names (goal-
// directed SABL over the environment's task hypotheses, or a scripted
// policy) and the environment state it acts in. Deterministic: the same
// block, seed and credited feedback give the same actions and beliefs, which
// is what lets a session be rebuilt by replaying its stored steps.

#include "learner/burlap2015/plan_memo.hpp"
#include "learner/cleanup/cleanup_world.hpp"
#include "learner/cleanup/goal_task.hpp"
#include "learner/cleanup/layout_json.hpp"
#include "learner/planning/environment_plans.hpp"
#include "learner/sabl/goal_sabl.hpp"
#include "server/training/agent.hpp"
#include "server/training/block_spec.hpp"

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace clicker::training {

class CleanupAgent final : public Agent {
public:
    // `plans` must cover environment.task_hypotheses (in that order) for
    // goal_sabl; it may be null for scripted. `memo` (optional) is shared by
    // the burlap-2015 policies of every session of this environment. Throws
    // std::invalid_argument for a block a live session cannot run
    // (check_block reports those first).
    CleanupAgent(const BlockSpec& spec, const learner::cleanup::Environment& environment,
                 std::shared_ptr<const learner::planning::EnvironmentPlans> plans, std::uint64_t seed,
                 std::shared_ptr<learner::burlap2015::PlanMemo> memo = nullptr);

    [[nodiscard]] Choice choose() override;
    void apply(learner::ActionId action) override;
    void credit(learner::Feedback feedback) override;

    [[nodiscard]] nlohmann::json environment_json() const override;
    [[nodiscard]] nlohmann::json state_json() const override;
    [[nodiscard]] nlohmann::json step_fields() const override;
    // Its id in the state space, or the positions' JSON.
    [[nodiscard]] std::string state_key() const override;
    [[nodiscard]] std::string action_name(learner::ActionId a) const override;
    [[nodiscard]] bool at_target_goal() const override;
    // The learner's most likely task is the target task (goal_sabl only).
    [[nodiscard]] bool learned() const override;
    // P(t | F) by task name (goal_sabl), or null.
    [[nodiscard]] nlohmann::json beliefs() const override;
    // On some shortest plan to the target task's goal (goal_sabl with the
    // target among the environment's tasks), else unknown.
    [[nodiscard]] std::optional<bool> optimal(learner::ActionId a) const override;
    // goal_sabl: {"strategy_beliefs": {name: P(k | F)}}, the strategy
    // posterior a `carry` block of the same dog starts from (server/language).
    [[nodiscard]] nlohmann::json facts() const override;

    [[nodiscard]] const learner::cleanup::Positions& positions() const { return positions_; }
    [[nodiscard]] const std::string& target_task_name() const { return target_name_; }
    [[nodiscard]] const learner::cleanup::CleanupWorld& world() const { return world_; }
    [[nodiscard]] std::int64_t steps_taken() const { return steps_; }

private:
    learner::speed::EntropyBase entropy_base_; // all it keeps of the block: the rest is in the session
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
