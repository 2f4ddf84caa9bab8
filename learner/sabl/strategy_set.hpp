#pragma once
// A discrete set of feedback strategies with a probability for each: the
// strategy half of goal-directed SABL's hypothesis space.

#include "learner/core/feedback_model.hpp"

#include <Eigen/Core>

#include <string_view>
#include <vector>

namespace clicker::learner::sabl {

struct StrategySet {
    std::vector<FeedbackStrategy> strategies;
    Eigen::VectorXd prior; // one entry per strategy, same order

    // The index of the strategy called name; throws std::invalid_argument if absent.
    [[nodiscard]] std::size_t index_of(std::string_view name) const;
};

// The set the July-2015 AMT study used (names exactly as in its .sbeliefs
// logs): balanced (0.75, 0.75, 0.1), R+/P- (0.75, 0.85, 0.1) and
// R-/P+ (0.85, 0.75, 0.1), with prior 0.32 / 0.36 / 0.32.
[[nodiscard]] StrategySet default_2015_strategies();

// Throws std::invalid_argument unless there is at least one strategy, every
// strategy is valid, names are unique, and the prior has one non-negative
// entry per strategy summing to 1 (within 1e-6).
void validate(const StrategySet& set);

} // namespace clicker::learner::sabl
