#include "learner/trainers/rate_distribution.hpp"

#include <cmath>
#include <random>
#include <stdexcept>

namespace clicker::learner::trainers {

void RateDistribution::validate() const
{
    if (!(mean >= 0.0 && mean <= 1.0) || !(sd >= 0.0) || !std::isfinite(sd)) {
        throw std::invalid_argument("a rate needs a mean from 0 to 1 and an sd >= 0");
    }
    if (sd > 0.0 && !(sd * sd < mean * (1.0 - mean))) {
        throw std::invalid_argument("a rate's sd must be below sqrt(mean (1 - mean)) (a Beta distribution)");
    }
}

// k = alpha + beta from mean m and variance v: v = m (1 - m) / (k + 1).
double RateDistribution::alpha() const { return mean * (mean * (1.0 - mean) / (sd * sd) - 1.0); }
double RateDistribution::beta() const { return (1.0 - mean) * (mean * (1.0 - mean) / (sd * sd) - 1.0); }

double RateDistribution::sample(Rng& rng) const
{
    if (sd == 0.0) {
        return mean;
    }
    std::gamma_distribution<double> x(alpha(), 1.0);
    std::gamma_distribution<double> y(beta(), 1.0);
    const double a = x(rng);
    const double b = y(rng);
    return a + b > 0.0 ? a / (a + b) : mean;
}

RateDistribution RateDistribution::from_beta(double alpha, double beta)
{
    if (!(alpha > 0.0) || !(beta > 0.0)) {
        throw std::invalid_argument("Beta parameters must be positive");
    }
    const double k = alpha + beta;
    return {alpha / k, std::sqrt(alpha * beta / (k * k * (k + 1.0)))};
}

} // namespace clicker::learner::trainers
