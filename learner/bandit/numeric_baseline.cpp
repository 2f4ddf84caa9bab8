#include "learner/bandit/numeric_baseline.hpp"

#include "learner/bandit/argmax.hpp"

#include <stdexcept>
#include <utility>
#include <vector>

namespace clicker::learner::bandit {

NumericBaseline::NumericBaseline(std::size_t num_observations, std::size_t num_actions, NumericVariant variant,
                                 Rng rng, double alpha, double explore_epsilon)
    : variant_(variant), rng_(std::move(rng)), alpha_(alpha), explore_(explore_epsilon)
{
    if (num_observations == 0 || num_actions == 0) {
        throw std::invalid_argument("NumericBaseline needs at least one observation and one action");
    }
    if (!(alpha_ > 0.0 && alpha_ <= 1.0)) {
        throw std::invalid_argument("NumericBaseline alpha must lie in (0, 1]");
    }
    if (!(explore_ >= 0.0 && explore_ <= 1.0)) {
        throw std::invalid_argument("NumericBaseline explore_epsilon must lie in [0, 1]");
    }
    h_ = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(num_observations), static_cast<Eigen::Index>(num_actions));
}

void NumericBaseline::check(StateId o) const
{
    if (o >= static_cast<std::size_t>(h_.rows())) {
        throw std::invalid_argument("NumericBaseline: observation out of range");
    }
}

ActionId NumericBaseline::choose_action(StateId o)
{
    check(o);
    if (coin(explore_, rng_)) {
        return random_action(num_actions(), rng_);
    }
    return random_argmax(h_, static_cast<Eigen::Index>(o), rng_);
}

void NumericBaseline::observe(const Transition& step, const HumanInput& input)
{
    update(step.state, step.action, input.feedback);
}

void NumericBaseline::update(StateId o, ActionId a, Feedback f)
{
    check(o);
    if (a >= num_actions()) {
        throw std::invalid_argument("NumericBaseline: action out of range");
    }
    double& h = h_(static_cast<Eigen::Index>(o), static_cast<Eigen::Index>(a));
    switch (f) {
    case Feedback::reward: h += alpha_ * (1.0 - h); break;
    case Feedback::punish: h += alpha_ * (-1.0 - h); break;
    case Feedback::none:
        if (variant_ == NumericVariant::m_plus_0) {
            h -= alpha_ * h;
        }
        break;
    }
}

Eigen::VectorXd NumericBaseline::action_distribution(StateId o) const
{
    check(o);
    const std::vector<ActionId> best = argmax_set(h_, static_cast<Eigen::Index>(o));
    Eigen::VectorXd p = Eigen::VectorXd::Zero(h_.cols());
    for (ActionId a : best) {
        p(static_cast<Eigen::Index>(a)) = 1.0 / static_cast<double>(best.size());
    }
    return p;
}

} // namespace clicker::learner::bandit
