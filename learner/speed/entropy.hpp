#pragma once
// LAMBDAS' uncertainty measure: the entropy of the agent's action
// distribution. Two readings (a block's speed "entropy" switch):
//  * normalised: in base |A(s)|, so that it lies in [0, 1] whatever the
//    number of applicable actions, as the authors' code computes it
//    (SABLAgent.getPolicyEntropy) and so as the 2015 study ran;
//  * natural: in base e, as Peng et al. 2016 print it (Eq. 1), up to
//    ln |A(s)| (1.61 with five actions).

#include <Eigen/Core>

#include <cstddef>

namespace clicker::learner::speed {

enum class EntropyBase { normalised, natural };

// H = -sum_a p(a) log_{n} p(a) with n = num_applicable; zero entries are
// skipped (0 log 0 = 0), and H = 0 when n <= 1. Throws std::invalid_argument
// for negative or non-finite entries.
[[nodiscard]] double normalised_entropy(const Eigen::Ref<const Eigen::VectorXd>& p, std::size_t num_applicable);

// H = -sum_a p(a) ln p(a) (0 log 0 = 0), and H = 0 when num_applicable <= 1.
// Throws as normalised_entropy.
[[nodiscard]] double natural_entropy(const Eigen::Ref<const Eigen::VectorXd>& p, std::size_t num_applicable);

// The entropy in the given reading.
[[nodiscard]] double action_entropy(const Eigen::Ref<const Eigen::VectorXd>& p, std::size_t num_applicable,
                                    EntropyBase base);

} // namespace clicker::learner::speed
