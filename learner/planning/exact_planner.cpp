#include "learner/planning/exact_planner.hpp"

#include "learner/cleanup/cleanup_world.hpp"

#include <stdexcept>
#include <string>

namespace clicker::learner::planning {

namespace {
constexpr ActionId noop = cleanup::id(cleanup::Action::noop);
}

ExactPlanner::ExactPlanner(std::shared_ptr<const cleanup::StateSpace> space, const ReverseGraph& reverse,
                           cleanup::GoalTask task)
    : space_(std::move(space)), task_(std::move(task))
{
    if (!space_) {
        throw std::invalid_argument("exact planner: null state space");
    }
    if (reverse.num_states() != space_->size()) {
        throw std::invalid_argument("exact planner: reverse graph has " + std::to_string(reverse.num_states()) +
                                    " states, the space " + std::to_string(space_->size()));
    }
    plan(reverse);
}

ExactPlanner::ExactPlanner(std::shared_ptr<const cleanup::StateSpace> space, cleanup::GoalTask task)
    : space_(std::move(space)), task_(std::move(task))
{
    if (!space_) {
        throw std::invalid_argument("exact planner: null state space");
    }
    plan(ReverseGraph(*space_));
}

void ExactPlanner::plan(const ReverseGraph& reverse)
{
    const std::size_t n = space_->size();
    distance_.assign(n, unreachable);
    std::vector<std::uint32_t> frontier;
    frontier.reserve(n);
    cleanup::Positions p;
    for (StateId s = 0; s < n; ++s) {
        space_->positions_into(s, p);
        if (task_.satisfied(space_->world(), p)) {
            distance_[s] = 0;
            frontier.push_back(static_cast<std::uint32_t>(s));
        }
    }
    num_goals_ = frontier.size();
    // frontier is the BFS queue: states in order of distance.
    for (std::size_t head = 0; head < frontier.size(); ++head) {
        const std::uint32_t t = frontier[head];
        const std::uint32_t d = distance_[t] + 1;
        for (const std::uint32_t s : reverse.predecessors(t)) {
            if (distance_[s] == unreachable) {
                distance_[s] = d;
                frontier.push_back(s);
            }
        }
    }
}

std::uint32_t ExactPlanner::distance(StateId s) const
{
    if (s >= distance_.size()) {
        throw std::invalid_argument("exact planner: state " + std::to_string(s) + " out of range");
    }
    return distance_[s];
}

std::uint8_t ExactPlanner::optimal_mask(StateId s) const
{
    const std::uint32_t d = distance(s);
    if (d == 0) {
        return static_cast<std::uint8_t>(1U << noop);
    }
    std::uint8_t mask = 0;
    for (ActionId a = 0; a < noop; ++a) {
        const StateId t = space_->next(s, a);
        if (t == cleanup::StateSpace::none) {
            continue;
        }
        if (d == unreachable || distance_[t] + 1 == d) {
            mask = static_cast<std::uint8_t>(mask | (1U << a));
        }
    }
    return mask;
}

std::vector<ActionId> ExactPlanner::optimal_actions(StateId s) const
{
    const std::uint8_t mask = optimal_mask(s);
    std::vector<ActionId> out;
    for (ActionId a = 0; a < cleanup::num_actions; ++a) {
        if ((mask & (1U << a)) != 0) {
            out.push_back(a);
        }
    }
    return out;
}

} // namespace clicker::learner::planning
