#pragma once
// Everything the exact planner precomputes for one environment: its state
// space and one ExactPlanner per task hypothesis. Built once (per layout and
// task list) and shared read-only by every session, from any thread; each
// session makes its own cheap ExactTaskPolicy objects over the planners.

#include "learner/cleanup/cleanup_world.hpp"
#include "learner/cleanup/layout.hpp"
#include "learner/cleanup/state_space.hpp"
#include "learner/planning/exact_planner.hpp"
#include "learner/planning/exact_task_policy.hpp"
#include "learner/sabl/task_policy.hpp"

#include <memory>
#include <string>
#include <vector>

namespace clicker::learner::planning {

class EnvironmentPlans {
public:
    // Tasks by name in the caller's order (e.g. environments.json
    // task_hypotheses, the order the 2015 logs use). Throws
    // std::invalid_argument for an empty list, an unparsable name or a bad
    // layout.
    EnvironmentPlans(const cleanup::Layout& layout, const std::vector<std::string>& task_names,
                     cleanup::WorldOptions options = {});

    [[nodiscard]] const std::shared_ptr<const cleanup::StateSpace>& space() const noexcept { return space_; }
    [[nodiscard]] std::size_t num_tasks() const noexcept { return planners_.size(); }
    [[nodiscard]] const std::shared_ptr<const ExactPlanner>& planner(std::size_t task) const;
    // The index of a task name, or throws std::invalid_argument.
    [[nodiscard]] std::size_t task_index(const std::string& name) const;

    // One ExactTaskPolicy per task, in task order, over the shared planners.
    [[nodiscard]] std::vector<std::unique_ptr<sabl::TaskPolicy>> make_policies() const;

    // Bytes kept: the state space plus every planner's distances.
    [[nodiscard]] std::size_t memory_bytes() const noexcept;

private:
    std::shared_ptr<const cleanup::StateSpace> space_;
    std::vector<std::shared_ptr<const ExactPlanner>> planners_;
};

} // namespace clicker::learner::planning
