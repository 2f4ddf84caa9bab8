#include "learner/core/feedback_model.hpp"

#include <stdexcept>

namespace clicker::learner {

namespace {
bool in_unit_interval(double x) { return x >= 0.0 && x <= 1.0; }
} // namespace

void validate(const FeedbackStrategy& k)
{
    if (!in_unit_interval(k.mu_plus) || !in_unit_interval(k.mu_minus) || !in_unit_interval(k.epsilon)) {
        throw std::invalid_argument("feedback strategy '" + k.name + "': mu+, mu- and epsilon must lie in [0, 1]");
    }
}

double feedback_likelihood(const FeedbackStrategy& k, Feedback f, bool action_right)
{
    // The trainer's judgement is "right" with probability (1 - eps) when the
    // action is right, and with probability eps when it is wrong.
    // Both terms are written out (not 1 - x) so the products match the
    // original Java arithmetic bit for bit.
    const double judged_right = action_right ? 1.0 - k.epsilon : k.epsilon;
    const double judged_wrong = action_right ? k.epsilon : 1.0 - k.epsilon;
    switch (f) {
    case Feedback::reward: return judged_right * (1.0 - k.mu_plus);
    case Feedback::punish: return judged_wrong * (1.0 - k.mu_minus);
    case Feedback::none: return judged_right * k.mu_plus + judged_wrong * k.mu_minus;
    }
    throw std::invalid_argument("unknown feedback value");
}

} // namespace clicker::learner
