#pragma once
// LAMBDAS' uncertainty measure: the entropy of the agent's action
// distribution in base |A(s)|, so that it lies in [0, 1] whatever the number
// of applicable actions (SABLAgent.getPolicyEntropy).

#include <Eigen/Core>

#include <cstddef>

namespace clicker::learner::speed {

// H = -sum_a p(a) log_{n} p(a) with n = num_applicable; zero entries are
// skipped (0 log 0 = 0), and H = 0 when n <= 1. Throws std::invalid_argument
// for negative or non-finite entries.
[[nodiscard]] double normalised_entropy(const Eigen::Ref<const Eigen::VectorXd>& p, std::size_t num_applicable);

} // namespace clicker::learner::speed
