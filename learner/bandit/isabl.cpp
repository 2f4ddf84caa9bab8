#include "learner/bandit/isabl.hpp"

#include "learner/bandit/argmax.hpp"
#include "learner/core/feedback_model.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <stdexcept>
#include <utility>

namespace clicker::learner::bandit {

using Index = Eigen::Index;

ISabl::ISabl(std::size_t num_observations, std::size_t num_actions, IsablOptions options, Rng rng)
    : num_actions_(num_actions), options_(options), rng_(std::move(rng))
{
    if (num_observations == 0 || num_actions == 0) {
        throw std::invalid_argument("ISabl needs at least one observation and one action");
    }
    const double eps = options_.trainer_epsilon;
    if (!(eps > 0.0 && eps < 1.0)) {
        throw std::invalid_argument("ISabl trainer_epsilon must lie in (0, 1)");
    }
    if (!(options_.explore_epsilon >= 0.0 && options_.explore_epsilon <= 1.0)) {
        throw std::invalid_argument("ISabl explore_epsilon must lie in [0, 1]");
    }
    if (options_.resolution == 0 || options_.max_iterations == 0) {
        throw std::invalid_argument("ISabl resolution and max_iterations must be positive");
    }
    if (options_.window && *options_.window == 0) {
        throw std::invalid_argument("ISabl window must be positive (unset means all events)");
    }
    const auto obs = static_cast<Index>(num_observations);
    const auto acts = static_cast<Index>(num_actions);
    pos_ = Eigen::MatrixXd::Zero(obs, acts);
    neg_ = Eigen::MatrixXd::Zero(obs, acts);
    silent_ = Eigen::MatrixXd::Zero(obs, acts);

    const auto res = static_cast<Index>(options_.resolution);
    const double du = 1.0 / static_cast<double>(options_.resolution);
    const Index n = res * res;
    mu_plus_grid_.resize(n);
    mu_minus_grid_.resize(n);
    for (Index i = 0; i < res; ++i) {
        for (Index j = 0; j < res; ++j) {
            const Index p = i * res + j;
            // Left Riemann sum; (0,0) would make both silence terms 0.
            mu_plus_grid_(p) = (i == 0 && j == 0) ? 0.1 * du : static_cast<double>(i) * du;
            mu_minus_grid_(p) = (i == 0 && j == 0) ? 0.1 * du : static_cast<double>(j) * du;
        }
    }
    log_not_mu_plus_ = (1.0 - mu_plus_grid_).log();
    log_not_mu_minus_ = (1.0 - mu_minus_grid_).log();
    log_silent_right_ = ((1.0 - eps) * mu_plus_grid_ + eps * mu_minus_grid_).log();
    log_silent_wrong_ = (eps * mu_plus_grid_ + (1.0 - eps) * mu_minus_grid_).log();
    log_odds_ = std::log((1.0 - eps) / eps);
    reset();
}

void ISabl::reset()
{
    pos_.setZero();
    neg_.setZero();
    silent_.setZero();
    total_pos_ = total_neg_ = total_silent_ = 0.0;
    num_events_ = 0;
    recent_.clear();
    lambda_.resize(static_cast<std::size_t>(pos_.rows()));
    for (auto& a : lambda_) {
        a = random_action(num_actions_, rng_);
    }
    e_step();
}

void ISabl::check(StateId o, ActionId a) const
{
    if (o >= lambda_.size() || a >= num_actions_) {
        throw std::invalid_argument("ISabl: observation or action out of range");
    }
}

ActionId ISabl::choose_action(StateId o)
{
    check(o, 0);
    if (coin(options_.explore_epsilon, rng_)) {
        return random_action(num_actions_, rng_);
    }
    return lambda_[o];
}

void ISabl::observe(const Transition& step, const HumanInput& input)
{
    record(step.state, step.action, input.feedback);
    run_em();
}

void ISabl::record(StateId o, ActionId a, Feedback f)
{
    check(o, a);
    const auto r = static_cast<Index>(o);
    const auto c = static_cast<Index>(a);
    ++num_events_;
    switch (f) {
    case Feedback::reward:
        pos_(r, c) += 1.0;
        total_pos_ += 1.0;
        break;
    case Feedback::punish:
        neg_(r, c) += 1.0;
        total_neg_ += 1.0;
        break;
    case Feedback::none:
        silent_(r, c) += 1.0;
        total_silent_ += 1.0;
        break;
    }
    if (options_.window) {
        recent_.push_back(Event{o, a, f});
        if (recent_.size() > *options_.window) {
            const Event old = recent_.front();
            recent_.pop_front();
            if (old.f == Feedback::none) {
                silent_(static_cast<Index>(old.o), static_cast<Index>(old.a)) -= 1.0;
                total_silent_ -= 1.0;
            }
        }
    }
}

void ISabl::e_step()
{
    double right_silent = 0.0;
    for (std::size_t o = 0; o < lambda_.size(); ++o) {
        right_silent += silent_(static_cast<Index>(o), static_cast<Index>(lambda_[o]));
    }
    const double wrong_silent = total_silent_ - right_silent;
    const Eigen::ArrayXd log_w = total_pos_ * log_not_mu_plus_ + total_neg_ * log_not_mu_minus_ +
                                 right_silent * log_silent_right_ + wrong_silent * log_silent_wrong_;
    const Eigen::ArrayXd w = (log_w - log_w.maxCoeff()).exp();
    const double z = w.sum();
    silence_weight_ = (w * (log_silent_right_ - log_silent_wrong_)).sum() / z;
    mu_plus_ = (w * mu_plus_grid_).sum() / z;
    mu_minus_ = (w * mu_minus_grid_).sum() / z;
}

std::vector<ActionId> ISabl::m_step()
{
    const Eigen::MatrixXd score = (pos_ - neg_) * log_odds_ + silent_ * silence_weight_;
    std::vector<ActionId> next(lambda_.size());
    for (std::size_t o = 0; o < lambda_.size(); ++o) {
        const auto row = static_cast<Index>(o);
        const std::vector<ActionId> best = argmax_set(score, row);
        if (std::find(best.begin(), best.end(), lambda_[o]) != best.end()) {
            next[o] = lambda_[o];
        } else if (best.size() == 1) {
            next[o] = best.front();
        } else {
            std::uniform_int_distribution<std::size_t> pick(0, best.size() - 1);
            next[o] = best[pick(rng_)];
        }
    }
    return next;
}

std::size_t ISabl::run_em()
{
    for (auto& a : lambda_) {
        a = random_action(num_actions_, rng_);
    }
    std::size_t iterations = 0;
    while (iterations < options_.max_iterations) {
        e_step();
        std::vector<ActionId> next = m_step();
        ++iterations;
        const bool same = next == lambda_;
        lambda_ = std::move(next);
        if (same) {
            break;
        }
    }
    e_step(); // the mu estimate for the lambda we keep
    return iterations;
}

Eigen::VectorXd ISabl::action_distribution(StateId o) const
{
    check(o, 0);
    const FeedbackStrategy k{"estimate", mu_plus_, mu_minus_, options_.trainer_epsilon};
    const std::array<Feedback, 3> fs{Feedback::reward, Feedback::punish, Feedback::none};
    const auto row = static_cast<Index>(o);
    const std::array<const Eigen::MatrixXd*, 3> counts{&pos_, &neg_, &silent_};
    Eigen::VectorXd log_p = Eigen::VectorXd::Zero(static_cast<Index>(num_actions_));
    for (std::size_t i = 0; i < fs.size(); ++i) {
        const double log_right = std::log(feedback_likelihood(k, fs[i], true));
        const double log_wrong = std::log(feedback_likelihood(k, fs[i], false));
        for (Index a = 0; a < log_p.size(); ++a) {
            const double n = (*counts[i])(row, a);
            if (n == 0.0) {
                continue;
            }
            for (Index b = 0; b < log_p.size(); ++b) {
                log_p(b) += n * (a == b ? log_right : log_wrong);
            }
        }
    }
    const Eigen::ArrayXd p = (log_p.array() - log_p.maxCoeff()).exp();
    return p / p.sum();
}

} // namespace clicker::learner::bandit
