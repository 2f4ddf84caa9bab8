#include "learner/shaping/q_shaping.hpp"

#include <random>
#include <stdexcept>
#include <string>

namespace clicker::learner::shaping {

namespace {

void check_unit(double v, const char* name)
{
    if (!(v >= 0.0 && v <= 1.0))
        throw std::invalid_argument(std::string("q-shaping: ") + name + " must be in [0, 1]");
}

} // namespace

QShaping::QShaping(ActionTable actions, QShapingConfig config, Rng rng)
    : actions_(std::move(actions)), config_(config), rng_(rng),
      q_(Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(actions_.num_states()),
                               static_cast<Eigen::Index>(actions_.num_actions()))),
      visited_(actions_.num_states(), false)
{
    check_unit(config_.alpha, "alpha");
    check_unit(config_.gamma, "gamma");
    check_unit(config_.epsilon, "epsilon");
}

double QShaping::q(StateId s, ActionId a) const
{
    if (s >= actions_.num_states() || a >= actions_.num_actions())
        throw std::invalid_argument("q-shaping: q out of range");
    return q_(static_cast<Eigen::Index>(s), static_cast<Eigen::Index>(a));
}

bool QShaping::visited(StateId s) const
{
    if (s >= visited_.size())
        throw std::invalid_argument("q-shaping: no state " + std::to_string(s));
    return visited_[s];
}

ActionId QShaping::choose_action(StateId s)
{
    const std::vector<ActionId>& set = actions_.actions(s);
    if (!visited_[s])
        return uniform_pick(set, rng_);
    std::uniform_real_distribution<double> coin(0.0, 1.0);
    if (coin(rng_) < config_.epsilon)
        return uniform_pick(set, rng_);
    return uniform_pick(actions_.argmax(s, q_.row(static_cast<Eigen::Index>(s)).transpose()), rng_);
}

double QShaping::shaping_reward(const Transition& step, const HumanInput& input) const
{
    if (config_.mode == Mode::sfra)
        return static_cast<double>(static_cast<int>(input.feedback));
    if (!input.suggested_action)
        return 0.0;
    return *input.suggested_action == step.action ? 1.0 : -1.0;
}

void QShaping::observe(const Transition& step, const HumanInput& input)
{
    if (!actions_.applicable(step.state, step.action))
        throw std::invalid_argument("q-shaping: action " + std::to_string(step.action)
                                    + " is not applicable in state " + std::to_string(step.state));
    const double future = step.terminal
                              ? 0.0
                              : config_.gamma
                                    * actions_.max(step.next_state,
                                                   q_.row(static_cast<Eigen::Index>(step.next_state)).transpose());
    double& value = q_(static_cast<Eigen::Index>(step.state), static_cast<Eigen::Index>(step.action));
    value += config_.alpha * (step.reward + shaping_reward(step, input) + future - value);
    visited_[step.state] = true;
}

Eigen::VectorXd QShaping::action_distribution(StateId s) const
{
    const std::vector<ActionId>& set = actions_.actions(s);
    Eigen::VectorXd p = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(actions_.num_actions()));
    const double n = static_cast<double>(set.size());
    if (!visited_[s]) {
        for (const ActionId a : set)
            p(static_cast<Eigen::Index>(a)) = 1.0 / n;
        return p;
    }
    for (const ActionId a : set)
        p(static_cast<Eigen::Index>(a)) = config_.epsilon / n;
    const std::vector<ActionId> best = actions_.argmax(s, q_.row(static_cast<Eigen::Index>(s)).transpose());
    for (const ActionId a : best)
        p(static_cast<Eigen::Index>(a)) += (1.0 - config_.epsilon) / static_cast<double>(best.size());
    return p;
}

} // namespace clicker::learner::shaping
