#pragma once
// pi_t: how the agent would act if task t were the one the trainer means.
// Goal-directed SABL reasons over one TaskPolicy per task hypothesis. Two
// kinds exist: the exact planner's (every optimal action, shared and
// immutable across sessions) and the 2015 BURLAP planner emulation (one
// action per state, with a per-session plan cache, hence non-const methods).

#include "learner/core/types.hpp"

#include <Eigen/Core>

namespace clicker::learner::sabl {

class TaskPolicy {
public:
    virtual ~TaskPolicy() = default;

    // pi_t(a | s) for every action of the domain; in t's goal states all
    // mass is on noop.
    [[nodiscard]] virtual Eigen::VectorXd distribution(StateId s) = 0;

    // Whether action a counts as right for t in s (the likelihood's test):
    // pi_t(a|s) >= max_b pi_t(b|s) - 0.01, as in the authors' code.
    [[nodiscard]] virtual bool is_right(StateId s, ActionId a) = 0;

    // The action the agent takes when t is its most likely task; ties among
    // equally good actions are broken with rng.
    [[nodiscard]] virtual ActionId act(StateId s, Rng& rng) = 0;

protected:
    TaskPolicy() = default;
    TaskPolicy(const TaskPolicy&) = default;
    TaskPolicy& operator=(const TaskPolicy&) = default;
};

} // namespace clicker::learner::sabl
