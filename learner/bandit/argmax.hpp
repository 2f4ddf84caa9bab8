#pragma once
// Greedy choices over one row of an |O| x |A| table, shared by the
// contextual learners: all maximisers, or one of them at random.

#include "learner/core/types.hpp"

#include <Eigen/Core>

#include <vector>

namespace clicker::learner::bandit {

// The columns of row `row` equal to the row's maximum, in increasing order.
[[nodiscard]] std::vector<ActionId> argmax_set(const Eigen::Ref<const Eigen::MatrixXd>& table, Eigen::Index row);

// One maximiser of the row, uniformly at random among ties.
[[nodiscard]] ActionId random_argmax(const Eigen::Ref<const Eigen::MatrixXd>& table, Eigen::Index row, Rng& rng);

// A uniformly random action in 0..num_actions-1.
[[nodiscard]] ActionId random_action(std::size_t num_actions, Rng& rng);

// True with probability p.
[[nodiscard]] bool coin(double p, Rng& rng);

} // namespace clicker::learner::bandit
