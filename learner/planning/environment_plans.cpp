#include "learner/planning/environment_plans.hpp"

#include "learner/cleanup/goal_task.hpp"
#include "learner/planning/reverse_graph.hpp"

#include <stdexcept>

namespace clicker::learner::planning {

EnvironmentPlans::EnvironmentPlans(const cleanup::Layout& layout, const std::vector<std::string>& task_names,
                                   cleanup::WorldOptions options)
{
    if (task_names.empty()) {
        throw std::invalid_argument("environment plans: no tasks");
    }
    // Parse every name before the expensive part, so bad input fails fast.
    std::vector<cleanup::GoalTask> tasks;
    tasks.reserve(task_names.size());
    for (const std::string& name : task_names) {
        tasks.push_back(cleanup::GoalTask::parse(layout, name));
    }
    space_ = std::make_shared<const cleanup::StateSpace>(cleanup::CleanupWorld(layout, options));
    // The reverse graph is only needed while planning; it is dropped here.
    const ReverseGraph reverse(*space_);
    for (cleanup::GoalTask& task : tasks) {
        planners_.push_back(std::make_shared<const ExactPlanner>(space_, reverse, std::move(task)));
    }
}

const std::shared_ptr<const ExactPlanner>& EnvironmentPlans::planner(std::size_t task) const
{
    if (task >= planners_.size()) {
        throw std::invalid_argument("environment plans: task index " + std::to_string(task) + " out of range");
    }
    return planners_[task];
}

std::size_t EnvironmentPlans::task_index(const std::string& name) const
{
    for (std::size_t t = 0; t < planners_.size(); ++t) {
        if (planners_[t]->task().name() == name) {
            return t;
        }
    }
    throw std::invalid_argument("environment plans: no task named '" + name + "'");
}

std::vector<std::unique_ptr<sabl::TaskPolicy>> EnvironmentPlans::make_policies() const
{
    std::vector<std::unique_ptr<sabl::TaskPolicy>> out;
    out.reserve(planners_.size());
    for (const auto& p : planners_) {
        out.push_back(std::make_unique<ExactTaskPolicy>(p));
    }
    return out;
}

std::size_t EnvironmentPlans::memory_bytes() const noexcept
{
    std::size_t bytes = space_->memory_bytes();
    for (const auto& p : planners_) {
        bytes += p->memory_bytes();
    }
    return bytes;
}

} // namespace clicker::learner::planning
