#include "learner/speed/entropy.hpp"

#include <cmath>
#include <stdexcept>

namespace clicker::learner::speed {

double natural_entropy(const Eigen::Ref<const Eigen::VectorXd>& p, std::size_t num_applicable)
{
    for (Eigen::Index i = 0; i < p.size(); ++i) {
        if (!std::isfinite(p(i)) || p(i) < 0.0) {
            throw std::invalid_argument("entropy: probabilities must be finite and >= 0");
        }
    }
    if (num_applicable <= 1) {
        return 0.0;
    }
    double h = 0.0;
    for (Eigen::Index i = 0; i < p.size(); ++i) {
        if (p(i) > 0.0) {
            h -= p(i) * std::log(p(i));
        }
    }
    return h;
}

double action_entropy(const Eigen::Ref<const Eigen::VectorXd>& p, std::size_t num_applicable, EntropyBase base)
{
    return base == EntropyBase::natural ? natural_entropy(p, num_applicable) : normalised_entropy(p, num_applicable);
}

double normalised_entropy(const Eigen::Ref<const Eigen::VectorXd>& p, std::size_t num_applicable)
{
    for (Eigen::Index i = 0; i < p.size(); ++i) {
        if (!std::isfinite(p(i)) || p(i) < 0.0) {
            throw std::invalid_argument("normalised entropy: probabilities must be finite and >= 0");
        }
    }
    if (num_applicable <= 1) {
        return 0.0;
    }
    double h = 0.0;
    for (Eigen::Index i = 0; i < p.size(); ++i) {
        if (p(i) > 0.0) {
            h -= p(i) * std::log(p(i));
        }
    }
    return h / std::log(static_cast<double>(num_applicable));
}

} // namespace clicker::learner::speed
