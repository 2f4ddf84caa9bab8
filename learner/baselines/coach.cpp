#include "learner/baselines/coach.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

namespace clicker::learner::baselines {

Coach::Coach(shaping::ActionTable actions, CoachConfig config, Rng rng)
    : actions_(std::move(actions)), config_(config), rng_(rng),
      theta_(Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(actions_.num_states()),
                                   static_cast<Eigen::Index>(actions_.num_actions()))),
      trace_(Eigen::MatrixXd::Zero(theta_.rows(), theta_.cols()))
{
    if (!(config_.alpha > 0.0))
        throw std::invalid_argument("coach: alpha must be positive");
    if (!(config_.lambda >= 0.0 && config_.lambda <= 1.0))
        throw std::invalid_argument("coach: lambda must be in [0, 1]");
}

Eigen::VectorXd Coach::action_distribution(StateId s) const
{
    const std::vector<ActionId>& set = actions_.actions(s);
    const Eigen::Index row = static_cast<Eigen::Index>(s);
    // Subtract the max before exponentiating so large preferences stay finite.
    double top = theta_(row, static_cast<Eigen::Index>(set.front()));
    for (const ActionId a : set)
        top = std::max(top, theta_(row, static_cast<Eigen::Index>(a)));
    Eigen::VectorXd p = Eigen::VectorXd::Zero(theta_.cols());
    double z = 0.0;
    for (const ActionId a : set) {
        const double w = std::exp(theta_(row, static_cast<Eigen::Index>(a)) - top);
        p(static_cast<Eigen::Index>(a)) = w;
        z += w;
    }
    return p / z;
}

ActionId Coach::choose_action(StateId s)
{
    const Eigen::VectorXd p = action_distribution(s);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const double x = u(rng_);
    double cumulative = 0.0;
    const std::vector<ActionId>& set = actions_.actions(s);
    for (const ActionId a : set) {
        cumulative += p(static_cast<Eigen::Index>(a));
        if (x < cumulative)
            return a;
    }
    return set.back(); // rounding left x just above the total
}

void Coach::observe(const Transition& step, const HumanInput& input)
{
    if (!actions_.applicable(step.state, step.action))
        throw std::invalid_argument("coach: action " + std::to_string(step.action) + " is not applicable in state "
                                    + std::to_string(step.state));
    queue_.emplace_back(step.state, step.action);
    if (queue_.size() > config_.delay) {
        const auto [s, a] = queue_.front();
        queue_.pop_front();
        const Eigen::VectorXd pi = action_distribution(s);
        trace_ *= config_.lambda;
        const Eigen::Index row = static_cast<Eigen::Index>(s);
        for (const ActionId b : actions_.actions(s))
            trace_(row, static_cast<Eigen::Index>(b)) += (b == a ? 1.0 : 0.0) - pi(static_cast<Eigen::Index>(b));
        const double f = static_cast<double>(static_cast<int>(input.feedback));
        if (f != 0.0)
            theta_ += config_.alpha * f * trace_;
    }
    if (step.terminal)
        end_episode();
}

void Coach::end_episode()
{
    trace_.setZero();
    queue_.clear();
}

} // namespace clicker::learner::baselines
