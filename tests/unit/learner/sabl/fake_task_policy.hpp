#pragma once
// A deterministic TaskPolicy for tests: one fixed action per state (a table),
// pi_t is a point mass on it, and it counts its is_right queries.

#include "learner/sabl/task_policy.hpp"

#include <cstddef>
#include <vector>

namespace clicker::learner::sabl::testing {

class FakeTaskPolicy final : public TaskPolicy {
public:
    FakeTaskPolicy(std::vector<ActionId> action_per_state, std::size_t num_actions)
        : actions_(std::move(action_per_state)), num_actions_(num_actions) {}

    Eigen::VectorXd distribution(StateId s) override
    {
        Eigen::VectorXd p = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(num_actions_));
        p(static_cast<Eigen::Index>(actions_.at(s))) = 1.0;
        return p;
    }
    bool is_right(StateId s, ActionId a) override
    {
        ++queries;
        return actions_.at(s) == a;
    }
    ActionId act(StateId s, Rng&) override { return actions_.at(s); }

    std::size_t queries = 0;

private:
    std::vector<ActionId> actions_;
    std::size_t num_actions_;
};

} // namespace clicker::learner::sabl::testing
