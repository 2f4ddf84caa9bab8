#include "learner/baselines/tamer.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace clicker::learner::baselines {

Tamer::Tamer(shaping::ActionTable actions, TamerConfig config, Rng rng)
    : actions_(std::move(actions)), config_(config), rng_(rng),
      h_(Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(actions_.num_states()),
                               static_cast<Eigen::Index>(actions_.num_actions())))
{
    if (!(config_.alpha > 0.0 && config_.alpha <= 1.0))
        throw std::invalid_argument("tamer: alpha must be in (0, 1]");
    validate(config_.delay);
}

double Tamer::h(StateId s, ActionId a) const
{
    if (s >= actions_.num_states() || a >= actions_.num_actions())
        throw std::invalid_argument("tamer: h out of range");
    return h_(static_cast<Eigen::Index>(s), static_cast<Eigen::Index>(a));
}

ActionId Tamer::choose_action(StateId s)
{
    return shaping::uniform_pick(actions_.argmax(s, h_.row(static_cast<Eigen::Index>(s)).transpose()), rng_);
}

Eigen::VectorXd Tamer::action_distribution(StateId s) const
{
    const std::vector<ActionId> best = actions_.argmax(s, h_.row(static_cast<Eigen::Index>(s)).transpose());
    Eigen::VectorXd p = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(actions_.num_actions()));
    for (const ActionId a : best)
        p(static_cast<Eigen::Index>(a)) = 1.0 / static_cast<double>(best.size());
    return p;
}

void Tamer::update(StateId s, ActionId a, double label)
{
    double& value = h_(static_cast<Eigen::Index>(s), static_cast<Eigen::Index>(a));
    value += config_.alpha * (label - value);
}

void Tamer::observe(const Transition& step, const HumanInput& input)
{
    if (!actions_.applicable(step.state, step.action))
        throw std::invalid_argument("tamer: action " + std::to_string(step.action) + " is not applicable in state "
                                    + std::to_string(step.state));
    if (input.feedback != Feedback::none)
        update(step.state, step.action, static_cast<double>(static_cast<int>(input.feedback)));
}

void Tamer::record_action(StateId s, ActionId a, double t_start, double t_end)
{
    if (!actions_.applicable(s, a))
        throw std::invalid_argument("tamer: action " + std::to_string(a) + " is not applicable in state "
                                    + std::to_string(s));
    if (!(t_end >= t_start))
        throw std::invalid_argument("tamer: an action event ends before it starts");
    if (t_start < last_end_)
        throw std::invalid_argument("tamer: action events must be recorded in order without overlap");
    events_.push_back(Event{s, a, t_start, t_end});
    last_end_ = t_end;
}

void Tamer::record_press(double value, double t)
{
    presses_.push_back(Press{value, t});
}

void Tamer::record_press(Feedback f, double t)
{
    if (f == Feedback::none)
        return;
    record_press(static_cast<double>(static_cast<int>(f)), t);
}

void Tamer::finalise(const Event& e)
{
    double label = 0.0;
    for (const Press& p : presses_)
        label += p.h * credit(config_.delay, e.t_start, e.t_end, p.t);
    if (label != 0.0)
        update(e.state, e.action, label);
}

void Tamer::drop_spent_presses()
{
    // A press can credit an event only if t_press - t_start > lower; every
    // pending or future event starts at or after `horizon`.
    const double horizon = events_.empty() ? last_end_ : events_.front().t_start;
    const double cutoff = horizon + config_.delay.lower;
    presses_.erase(std::remove_if(presses_.begin(), presses_.end(), [&](const Press& p) { return p.t <= cutoff; }),
                   presses_.end());
}

std::size_t Tamer::advance(double now)
{
    std::size_t done = 0;
    while (!events_.empty() && now >= events_.front().t_end + config_.delay.upper) {
        finalise(events_.front());
        events_.pop_front();
        ++done;
    }
    drop_spent_presses();
    return done;
}

std::size_t Tamer::flush()
{
    const std::size_t done = events_.size();
    for (const Event& e : events_)
        finalise(e);
    events_.clear();
    drop_spent_presses();
    return done;
}

} // namespace clicker::learner::baselines
