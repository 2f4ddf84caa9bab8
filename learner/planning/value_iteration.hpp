#pragma once
// Value iteration on a matrix MDP: V <- max_a (R(., a) + gamma T_a V) until
// the largest change is below the tolerance (or max_sweeps).

#include "learner/planning/mdp.hpp"

#include <Eigen/Core>

#include <cstddef>

namespace clicker::learner::planning {

struct ValueIterationOptions {
    double discount = 0.95;        // in [0, 1]; 1 only converges with proper terminal states
    double tolerance = 1e-10;      // stop when max_s |V_new(s) - V(s)| < tolerance
    std::size_t max_sweeps = 100000;
};

struct ValueIterationResult {
    Eigen::VectorXd values; // V(s); 0 in terminal states and states with no available action
    Eigen::MatrixXd q;      // S x A: R + gamma T V, -infinity where the action is not available
    std::size_t sweeps = 0;
    double residual = 0.0;  // the last sweep's largest change
    bool converged = false;
};

// Throws std::invalid_argument for an invalid MDP (see validate) or options.
[[nodiscard]] ValueIterationResult value_iteration(const Mdp& mdp, const ValueIterationOptions& options = {});

} // namespace clicker::learner::planning
