#pragma once
// pi_t from the exact planner: uniform over every optimal action (noop in
// t's goal states). It only reads a shared immutable ExactPlanner, so one
// planner per (environment, task) serves every session.

#include "learner/core/types.hpp"
#include "learner/planning/exact_planner.hpp"
#include "learner/sabl/task_policy.hpp"

#include <Eigen/Core>

#include <memory>

namespace clicker::learner::planning {

class ExactTaskPolicy final : public sabl::TaskPolicy {
public:
    explicit ExactTaskPolicy(std::shared_ptr<const ExactPlanner> planner);

    // Length cleanup::num_actions; 1/|optimal| on each optimal action.
    [[nodiscard]] Eigen::VectorXd distribution(StateId s) override;
    // a is one of the optimal actions (the uniform distribution makes this
    // the same as pi(a|s) >= max_b pi(b|s) - 0.01).
    [[nodiscard]] bool is_right(StateId s, ActionId a) override;
    // Uniform among the optimal actions; draws from rng only on a tie.
    [[nodiscard]] ActionId act(StateId s, Rng& rng) override;

    [[nodiscard]] const ExactPlanner& planner() const noexcept { return *planner_; }

private:
    std::shared_ptr<const ExactPlanner> planner_;
};

} // namespace clicker::learner::planning
