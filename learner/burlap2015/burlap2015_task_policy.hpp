#pragma once
// pi_t as the July-2015 study computed it:
// NoopOnTermPolicy(DDPlannerPolicy(SokoAMDPPlanner)). In t's goal states the
// action is noop; elsewhere it is exactly one action, read from this task's
// plan cache, replanning from the state on a miss. The plan is made from the
// start state at construction, as SokoAMDPPlannerPolicyGen did, and the
// cache lives as long as the policy (a repeated command kept its policies).
// Because the cache changes with every miss, the same state can get a
// different action later in a session: that is the behaviour being emulated.

#include "learner/burlap2015/amdp_planner.hpp"
#include "learner/cleanup/goal_task.hpp"
#include "learner/cleanup/state_space.hpp"
#include "learner/sabl/task_policy.hpp"

#include <Eigen/Core>

#include <memory>
#include <optional>

namespace clicker::learner::burlap2015 {

// The planner's task for a single-literal GoalTask; throws
// std::invalid_argument for a conjunction (the 2015 planner read only the
// first literal, and the study's tasks had one).
[[nodiscard]] Subgoal subgoal_of(const cleanup::GoalTask& task);

// The world the planner searched in: the same layout with pull and without noop.
[[nodiscard]] std::shared_ptr<const cleanup::CleanupWorld> planning_world(const cleanup::CleanupWorld& world);

class Burlap2015TaskPolicy final : public sabl::TaskPolicy {
public:
    // `space` enumerates the states (its world has the noop action);
    // `planner_world` comes from planning_world(space->world()). Plans from
    // `start` right away. `memo` (optional) is shared by every policy of this
    // environment (see PlanMemo). Throws std::invalid_argument for null
    // arguments or a start id outside the space.
    Burlap2015TaskPolicy(std::shared_ptr<const cleanup::StateSpace> space,
                         std::shared_ptr<const cleanup::CleanupWorld> planner_world, cleanup::GoalTask task,
                         StateId start, std::shared_ptr<PlanMemo> memo = nullptr);

    // One-hot on the chosen action (all zeros in the one case BURLAP returned
    // null: a non-goal state that its own plan does not pass through).
    [[nodiscard]] Eigen::VectorXd distribution(StateId s) override;
    [[nodiscard]] bool is_right(StateId s, ActionId a) override;
    // Never random: the planner's single action (noop when it has none).
    [[nodiscard]] ActionId act(StateId s, Rng& rng) override;

    // The chosen action, or nullopt as above.
    [[nodiscard]] std::optional<ActionId> action(StateId s);

    [[nodiscard]] const cleanup::GoalTask& task() const noexcept { return task_; }
    [[nodiscard]] std::size_t cache_size() const noexcept { return cache_.size(); }
    [[nodiscard]] std::size_t num_plans() const noexcept { return num_plans_; }

private:
    std::shared_ptr<const cleanup::StateSpace> space_;
    cleanup::GoalTask task_;
    AmdpPlanner planner_;
    PlanCache cache_;
    std::size_t num_plans_ = 0;
    cleanup::Positions scratch_;
};

} // namespace clicker::learner::burlap2015
