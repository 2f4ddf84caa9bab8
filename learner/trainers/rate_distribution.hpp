#pragma once
// A probability that differs between trainers: Beta-distributed across the
// population, given by its mean and standard deviation (sd 0: every trainer
// has the mean). Mean and sd are what a population file states and what a
// fit reports; alpha and beta follow from them.

#include "learner/core/types.hpp"

namespace clicker::learner::trainers {

struct RateDistribution {
    double mean = 0.5;
    double sd = 0.0;

    // Throws std::invalid_argument unless mean is in [0, 1], sd >= 0, and
    // (for sd > 0) sd^2 < mean (1 - mean), the largest a Beta allows.
    void validate() const;
    // Beta(alpha, beta) with this mean and sd (only for sd > 0).
    [[nodiscard]] double alpha() const;
    [[nodiscard]] double beta() const;
    // One trainer's value.
    [[nodiscard]] double sample(Rng& rng) const;

    [[nodiscard]] static RateDistribution from_beta(double alpha, double beta);
    [[nodiscard]] static RateDistribution fixed(double value) { return {value, 0.0}; }
};

} // namespace clicker::learner::trainers
