#include "learner/bandit/contextual_sabl.hpp"

#include "learner/bandit/argmax.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace clicker::learner::bandit {

ContextualSabl::ContextualSabl(std::size_t num_observations, std::size_t num_actions, FeedbackStrategy strategy,
                               double explore_epsilon, Rng rng)
    : strategy_(std::move(strategy)), explore_(explore_epsilon), rng_(std::move(rng))
{
    if (num_observations == 0 || num_actions == 0) {
        throw std::invalid_argument("ContextualSabl needs at least one observation and one action");
    }
    validate(strategy_);
    if (!(explore_ >= 0.0 && explore_ <= 1.0)) {
        throw std::invalid_argument("ContextualSabl explore_epsilon must lie in [0, 1]");
    }
    log_post_.resize(static_cast<Eigen::Index>(num_observations), static_cast<Eigen::Index>(num_actions));
    reset();
}

void ContextualSabl::reset()
{
    log_post_.setConstant(-std::log(static_cast<double>(log_post_.cols())));
}

void ContextualSabl::check(StateId o) const
{
    if (o >= static_cast<std::size_t>(log_post_.rows())) {
        throw std::invalid_argument("ContextualSabl: observation out of range");
    }
}

ActionId ContextualSabl::choose_action(StateId o)
{
    check(o);
    if (coin(explore_, rng_)) {
        return random_action(num_actions(), rng_);
    }
    return map_action(o);
}

void ContextualSabl::observe(const Transition& step, const HumanInput& input)
{
    update(step.state, step.action, input.feedback);
}

void ContextualSabl::update(StateId o, ActionId a, Feedback f)
{
    check(o);
    if (a >= num_actions()) {
        throw std::invalid_argument("ContextualSabl: action out of range");
    }
    const auto row = static_cast<Eigen::Index>(o);
    const double log_right = std::log(feedback_likelihood(strategy_, f, true));
    const double log_wrong = std::log(feedback_likelihood(strategy_, f, false));
    Eigen::RowVectorXd next = log_post_.row(row);
    for (Eigen::Index b = 0; b < next.size(); ++b) {
        next(b) += static_cast<ActionId>(b) == a ? log_right : log_wrong;
    }
    const double top = next.maxCoeff();
    if (top == -std::numeric_limits<double>::infinity()) {
        return;
    }
    // Normalise per observation (log-sum-exp), as GammaFixedAgent does in
    // probability space, so the values never drift out of range.
    const double log_z = top + std::log((next.array() - top).exp().sum());
    log_post_.row(row) = next.array() - log_z;
}

ActionId ContextualSabl::map_action(StateId o)
{
    check(o);
    return random_argmax(log_post_, static_cast<Eigen::Index>(o), rng_);
}

std::vector<ActionId> ContextualSabl::map_actions(StateId o) const
{
    check(o);
    return argmax_set(log_post_, static_cast<Eigen::Index>(o));
}

Eigen::VectorXd ContextualSabl::action_distribution(StateId o) const
{
    check(o);
    return log_post_.row(static_cast<Eigen::Index>(o)).transpose().array().exp();
}

} // namespace clicker::learner::bandit
