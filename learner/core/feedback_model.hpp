#pragma once
// Loftin et al.'s model of a trainer who gives feedback as discrete
// communication: the trainer judges an action right or wrong (erring with
// probability epsilon) and then may stay silent, with a probability that
// depends on the judgement (mu_plus after "right", mu_minus after "wrong").

#include "learner/core/types.hpp"

#include <string>

namespace clicker::learner {

struct FeedbackStrategy {
    std::string name;
    double mu_plus = 0.0;  // P(no feedback | trainer judged the action right)
    double mu_minus = 0.0; // P(no feedback | trainer judged the action wrong)
    double epsilon = 0.0;  // P(trainer misjudges the action)
};

// p(f | the action is right (or wrong) for the hypothesis), the table in
// learner-algorithms.md section 1.1. Throws std::invalid_argument for
// parameters outside [0, 1].
[[nodiscard]] double feedback_likelihood(const FeedbackStrategy& k, Feedback f, bool action_right);

// Validates a strategy's parameters (each in [0, 1]).
void validate(const FeedbackStrategy& k);

} // namespace clicker::learner
