#include "learner/burlap2015/burlap2015_task_policy.hpp"

#include <stdexcept>

namespace clicker::learner::burlap2015 {

Subgoal subgoal_of(const cleanup::GoalTask& task)
{
    if (task.literals().size() != 1) {
        throw std::invalid_argument("burlap2015: the 2015 planner handles single-literal tasks only");
    }
    const cleanup::Literal& lit = task.literals().front();
    Subgoal g;
    g.region = lit.room;
    g.block = lit.block;
    g.kind = lit.predicate == cleanup::Predicate::agent_in_room ? Subgoal::Kind::agent_in_room
                                                                : Subgoal::Kind::block_in_room;
    return g;
}

std::shared_ptr<const cleanup::CleanupWorld> planning_world(const cleanup::CleanupWorld& world)
{
    cleanup::WorldOptions options;
    options.pull_enabled = true;
    options.noop_enabled = false;
    return std::make_shared<const cleanup::CleanupWorld>(world.layout(), options);
}

namespace {

// Validates the space before the planner member is built from the world.
std::shared_ptr<const cleanup::CleanupWorld> checked(const std::shared_ptr<const cleanup::StateSpace>& space,
                                                     std::shared_ptr<const cleanup::CleanupWorld> world)
{
    if (!space) {
        throw std::invalid_argument("Burlap2015TaskPolicy: null state space");
    }
    return world;
}

} // namespace

Burlap2015TaskPolicy::Burlap2015TaskPolicy(std::shared_ptr<const cleanup::StateSpace> space,
                                           std::shared_ptr<const cleanup::CleanupWorld> planner_world,
                                           cleanup::GoalTask task, StateId start, std::shared_ptr<PlanMemo> memo)
    : space_(std::move(space)), task_(std::move(task)),
      planner_(checked(space_, std::move(planner_world)), subgoal_of(task_), std::move(memo))
{
    if (start >= space_->size()) {
        throw std::invalid_argument("Burlap2015TaskPolicy: start state outside the space");
    }
    // SokoAMDPPlannerPolicyGen planned from the start unconditionally.
    space_->positions_into(start, scratch_);
    planner_.plan(scratch_, cache_);
    ++num_plans_;
}

std::optional<ActionId> Burlap2015TaskPolicy::action(StateId s)
{
    space_->positions_into(s, scratch_);
    if (task_.satisfied(space_->world(), scratch_)) {
        return cleanup::id(cleanup::Action::noop);
    }
    if (const auto hit = cache_.find(scratch_)) {
        return hit;
    }
    planner_.plan(scratch_, cache_);
    ++num_plans_;
    return cache_.find(scratch_);
}

Eigen::VectorXd Burlap2015TaskPolicy::distribution(StateId s)
{
    Eigen::VectorXd pi = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(cleanup::num_actions));
    if (const auto a = action(s)) {
        pi[static_cast<Eigen::Index>(*a)] = 1.0;
    }
    return pi;
}

bool Burlap2015TaskPolicy::is_right(StateId s, ActionId a)
{
    const auto chosen = action(s);
    return chosen && *chosen == a;
}

ActionId Burlap2015TaskPolicy::act(StateId s, Rng& /*rng*/)
{
    return action(s).value_or(cleanup::id(cleanup::Action::noop));
}

} // namespace clicker::learner::burlap2015
