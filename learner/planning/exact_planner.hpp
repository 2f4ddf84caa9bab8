#pragma once
// Exact shortest-path distances to a goal task's states, by one backwards
// BFS over the reversed successor table (unit cost per action, noop not a
// planning action). Immutable once built, so one planner per (environment,
// task) can be shared by every session.

#include "learner/cleanup/goal_task.hpp"
#include "learner/cleanup/state_space.hpp"
#include "learner/core/types.hpp"
#include "learner/planning/reverse_graph.hpp"

#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

namespace clicker::learner::planning {

class ExactPlanner {
public:
    static constexpr std::uint32_t unreachable = std::numeric_limits<std::uint32_t>::max();

    // `reverse` must be built from *space; it is only read during construction.
    ExactPlanner(std::shared_ptr<const cleanup::StateSpace> space, const ReverseGraph& reverse,
                 cleanup::GoalTask task);
    // Builds the reverse graph itself (use the other form for many tasks).
    ExactPlanner(std::shared_ptr<const cleanup::StateSpace> space, cleanup::GoalTask task);

    [[nodiscard]] const cleanup::StateSpace& space() const noexcept { return *space_; }
    [[nodiscard]] const cleanup::GoalTask& task() const noexcept { return task_; }

    // Actions from s to the nearest goal state; `unreachable` if none.
    [[nodiscard]] std::uint32_t distance(StateId s) const;
    [[nodiscard]] bool is_goal(StateId s) const { return distance(s) == 0; }

    // Bit a set for each optimal action in s: the applicable planning actions
    // whose successor is one step closer; in a goal state only noop (the
    // training interface's "stay"); where the goal is unreachable, every
    // applicable planning action (none is better than another).
    [[nodiscard]] std::uint8_t optimal_mask(StateId s) const;
    // The same as ids in increasing order.
    [[nodiscard]] std::vector<ActionId> optimal_actions(StateId s) const;

    [[nodiscard]] std::size_t num_goal_states() const noexcept { return num_goals_; }
    [[nodiscard]] std::size_t memory_bytes() const noexcept { return distance_.capacity() * sizeof(std::uint32_t); }

private:
    void plan(const ReverseGraph& reverse);

    std::shared_ptr<const cleanup::StateSpace> space_;
    cleanup::GoalTask task_;
    std::vector<std::uint32_t> distance_;
    std::size_t num_goals_ = 0;
};

} // namespace clicker::learner::planning
