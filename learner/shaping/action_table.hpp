#pragma once
// Which actions each state offers, for the tabular learners (Q-shaping here,
// TAMER and COACH in learner/baselines), with the two choices they share:
// the greedy set of a value row and a uniform pick from a set.

#include "learner/core/types.hpp"

#include <Eigen/Core>

#include <vector>

namespace clicker::learner::shaping {

class ActionTable {
public:
    // Every action in every state.
    ActionTable(std::size_t num_states, std::size_t num_actions);
    // applicable[s] lists the actions of s. Throws std::invalid_argument for
    // an empty list, an action >= num_actions, a repeated action, or no states.
    ActionTable(std::vector<std::vector<ActionId>> applicable, std::size_t num_actions);

    [[nodiscard]] std::size_t num_states() const { return applicable_.size(); }
    [[nodiscard]] std::size_t num_actions() const { return num_actions_; }
    // Throws std::invalid_argument for s out of range.
    [[nodiscard]] const std::vector<ActionId>& actions(StateId s) const;
    [[nodiscard]] bool applicable(StateId s, ActionId a) const;

    // The applicable actions of s whose value in row equals the maximum over
    // the applicable actions (exact ties).
    [[nodiscard]] std::vector<ActionId> argmax(StateId s, const Eigen::Ref<const Eigen::VectorXd>& row) const;
    // max over the applicable actions of s.
    [[nodiscard]] double max(StateId s, const Eigen::Ref<const Eigen::VectorXd>& row) const;

private:
    std::vector<std::vector<ActionId>> applicable_;
    std::size_t num_actions_;
};

// One element of a non-empty set, uniformly.
[[nodiscard]] ActionId uniform_pick(const std::vector<ActionId>& set, Rng& rng);

} // namespace clicker::learner::shaping
