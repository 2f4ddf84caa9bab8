#pragma once
// A finite MDP in matrix form, for planners other than the goal BFS (other
// reward functions, discounting, stochastic transitions).

#include "learner/cleanup/state_space.hpp"
#include "learner/core/types.hpp"

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <functional>
#include <vector>

namespace clicker::learner::planning {

struct Mdp {
    // transitions[a](s, s') = P(s' | s, a); an all-zero row means a is not
    // available in s. Row-major so that a row is one state's outcomes.
    std::vector<Eigen::SparseMatrix<double, Eigen::RowMajor>> transitions;
    Eigen::MatrixXd rewards;    // S x A: expected immediate reward of a in s
    std::vector<bool> terminal; // empty, or S flags; V = 0 in a terminal state
};

[[nodiscard]] inline std::size_t num_states(const Mdp& m) { return static_cast<std::size_t>(m.rewards.rows()); }
[[nodiscard]] inline std::size_t num_actions(const Mdp& m) { return m.transitions.size(); }

// Throws std::invalid_argument unless every matrix is S x S, rewards is
// S x A, terminal is empty or S long, and each row sums to 0 or 1 (1e-9).
void validate(const Mdp& m);

// The deterministic Cleanup MDP of a state space: one action per cleanup
// action (noop only if include_noop; else its matrix is empty, i.e. never
// available), R(s, a) = reward(s, a, next(s, a)).
[[nodiscard]] Mdp cleanup_mdp(const cleanup::StateSpace& space,
                              const std::function<double(StateId, ActionId, StateId)>& reward,
                              const std::function<bool(StateId)>& terminal, bool include_noop = false);

} // namespace clicker::learner::planning
