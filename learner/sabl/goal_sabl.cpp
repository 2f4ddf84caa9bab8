#include "learner/sabl/goal_sabl.hpp"

#include <cfloat>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace clicker::learner::sabl {

namespace {

using Index = Eigen::Index;

constexpr double sum_tolerance = 1e-6;

void validate_distribution(const Eigen::Ref<const Eigen::VectorXd>& p, std::size_t expected, const char* what)
{
    if (static_cast<std::size_t>(p.size()) != expected) {
        throw std::invalid_argument(std::string(what) + " has the wrong size");
    }
    double total = 0.0;
    for (Index i = 0; i < p.size(); ++i) {
        if (!std::isfinite(p(i)) || p(i) < 0.0) {
            throw std::invalid_argument(std::string(what) + " entries must be finite and non-negative");
        }
        total += p(i);
    }
    if (std::abs(total - 1.0) > sum_tolerance) {
        throw std::invalid_argument(std::string(what) + " must sum to 1");
    }
}

std::size_t feedback_index(Feedback f)
{
    switch (f) {
    case Feedback::punish: return 0;
    case Feedback::none: return 1;
    case Feedback::reward: return 2;
    }
    throw std::invalid_argument("unknown feedback value");
}

} // namespace

GoalSabl::GoalSabl(TaskPolicies policies, std::vector<std::string> task_names,
                   const Eigen::Ref<const Eigen::VectorXd>& task_prior, StrategySet strategies,
                   std::size_t num_actions, Rng rng)
    : num_actions_(num_actions), rng_(std::move(rng))
{
    if (num_actions_ == 0) {
        throw std::invalid_argument("GoalSabl needs at least one action");
    }
    validate(strategies);
    set_policies(std::move(policies), std::move(task_names));
    set_strategy_list(std::move(strategies.strategies));
    set_product(task_prior, strategies.prior);
}

void GoalSabl::set_policies(TaskPolicies policies, std::vector<std::string> task_names)
{
    if (policies.empty()) {
        throw std::invalid_argument("GoalSabl needs at least one task");
    }
    if (policies.size() != task_names.size()) {
        throw std::invalid_argument("GoalSabl needs one name per task policy");
    }
    for (const auto& p : policies) {
        if (!p) {
            throw std::invalid_argument("GoalSabl task policies must not be null");
        }
    }
    policies_ = std::move(policies);
    task_names_ = std::move(task_names);
    right_.assign(policies_.size(), 0);
}

void GoalSabl::set_strategy_list(std::vector<FeedbackStrategy> strategies)
{
    strategies_ = std::move(strategies);
    likelihood_.resize(strategies_.size());
    constexpr std::array<Feedback, 3> fs{Feedback::punish, Feedback::none, Feedback::reward};
    for (std::size_t k = 0; k < strategies_.size(); ++k) {
        for (std::size_t i = 0; i < fs.size(); ++i) {
            likelihood_[k][i][0] = feedback_likelihood(strategies_[k], fs[i], false);
            likelihood_[k][i][1] = feedback_likelihood(strategies_[k], fs[i], true);
        }
    }
}

void GoalSabl::set_product(const Eigen::Ref<const Eigen::VectorXd>& task_prior,
                           const Eigen::Ref<const Eigen::VectorXd>& strategy_prior)
{
    validate_distribution(task_prior, policies_.size(), "task prior");
    validate_distribution(strategy_prior, strategies_.size(), "strategy prior");
    const Index tasks = task_prior.size();
    const Index strats = strategy_prior.size();
    // Not renormalised: SABLAgent used the plain product of the two priors.
    joint_.resize(tasks, strats);
    for (Index t = 0; t < tasks; ++t) {
        for (Index k = 0; k < strats; ++k) {
            joint_(t, k) = task_prior(t) * strategy_prior(k);
        }
    }
    scratch_.resize(tasks, strats);
}

ActionId GoalSabl::choose_action(StateId s)
{
    return policies_[most_likely_task()]->act(s, rng_);
}

void GoalSabl::observe(const Transition& step, const HumanInput& input)
{
    update(step.state, step.action, input.feedback);
}

Eigen::VectorXd GoalSabl::action_distribution(StateId s) const
{
    const Eigen::VectorXd p_task = task_marginal();
    Eigen::VectorXd mix = Eigen::VectorXd::Zero(static_cast<Index>(num_actions_));
    for (std::size_t t = 0; t < policies_.size(); ++t) {
        const Eigen::VectorXd pi = policies_[t]->distribution(s);
        if (static_cast<std::size_t>(pi.size()) != num_actions_) {
            throw std::logic_error("task policy '" + task_names_[t] + "' returned a distribution of the wrong size");
        }
        mix += p_task(static_cast<Index>(t)) * pi;
    }
    return mix;
}

void GoalSabl::update(StateId s, ActionId a, Feedback f)
{
    const std::size_t fi = feedback_index(f);
    // One is_right query per task, in task order: the BURLAP emulation may
    // replan (and fill its cache) on the first query for a state.
    for (std::size_t t = 0; t < policies_.size(); ++t) {
        right_[t] = policies_[t]->is_right(s, a) ? 1 : 0;
    }
    const Index tasks = joint_.rows();
    const Index strats = joint_.cols();
    // The sum runs tasks-outer, strategies-inner, like the Java list of
    // joint entries; Eigen's vectorised sum() would reorder the additions.
    double sum = 0.0;
    for (Index t = 0; t < tasks; ++t) {
        const int r = right_[static_cast<std::size_t>(t)];
        for (Index k = 0; k < strats; ++k) {
            const double p = joint_(t, k) * likelihood_[static_cast<std::size_t>(k)][fi][static_cast<std::size_t>(r)];
            scratch_(t, k) = p;
            sum += p;
        }
    }
    if (!(sum >= DBL_MIN) || !std::isfinite(sum)) {
        update_in_log_space(right_, fi);
        return;
    }
    for (Index t = 0; t < tasks; ++t) {
        for (Index k = 0; k < strats; ++k) {
            // Division, not multiplication by 1/sum, as in the Java.
            joint_(t, k) = scratch_(t, k) / sum;
        }
    }
}

void GoalSabl::update_in_log_space(const std::vector<char>& right, std::size_t f_index)
{
    const Index tasks = joint_.rows();
    const Index strats = joint_.cols();
    constexpr double neg_inf = -std::numeric_limits<double>::infinity();
    double top = neg_inf;
    for (Index t = 0; t < tasks; ++t) {
        for (Index k = 0; k < strats; ++k) {
            const double l = likelihood_[static_cast<std::size_t>(k)][f_index][static_cast<std::size_t>(right[static_cast<std::size_t>(t)])];
            const double lp = (joint_(t, k) > 0.0 && l > 0.0) ? std::log(joint_(t, k)) + std::log(l) : neg_inf;
            scratch_(t, k) = lp;
            top = std::max(top, lp);
        }
    }
    if (top == neg_inf) {
        return; // the event is impossible under every hypothesis: keep the posterior
    }
    double sum = 0.0;
    for (Index t = 0; t < tasks; ++t) {
        for (Index k = 0; k < strats; ++k) {
            scratch_(t, k) = std::exp(scratch_(t, k) - top);
            sum += scratch_(t, k);
        }
    }
    for (Index t = 0; t < tasks; ++t) {
        for (Index k = 0; k < strats; ++k) {
            joint_(t, k) = scratch_(t, k) / sum;
        }
    }
}

std::size_t GoalSabl::most_likely_task() const
{
    std::size_t best = 0;
    double best_p = -std::numeric_limits<double>::infinity();
    for (Index t = 0; t < joint_.rows(); ++t) {
        double m = 0.0;
        for (Index k = 0; k < joint_.cols(); ++k) {
            m += joint_(t, k);
        }
        if (m > best_p) { // strict: the first of equal marginals wins
            best_p = m;
            best = static_cast<std::size_t>(t);
        }
    }
    return best;
}

Eigen::VectorXd GoalSabl::task_marginal() const
{
    Eigen::VectorXd m(joint_.rows());
    for (Index t = 0; t < joint_.rows(); ++t) {
        double sum = 0.0;
        for (Index k = 0; k < joint_.cols(); ++k) {
            sum += joint_(t, k);
        }
        m(t) = sum;
    }
    return m;
}

Eigen::VectorXd GoalSabl::strategy_marginal() const
{
    Eigen::VectorXd m(joint_.cols());
    for (Index k = 0; k < joint_.cols(); ++k) {
        double sum = 0.0;
        for (Index t = 0; t < joint_.rows(); ++t) {
            sum += joint_(t, k);
        }
        m(k) = sum;
    }
    return m;
}

void GoalSabl::set_joint(const Eigen::Ref<const Eigen::MatrixXd>& joint)
{
    if (joint.rows() != joint_.rows() || joint.cols() != joint_.cols()) {
        throw std::invalid_argument("joint must be tasks x strategies");
    }
    double total = 0.0;
    for (Index t = 0; t < joint.rows(); ++t) {
        for (Index k = 0; k < joint.cols(); ++k) {
            if (!std::isfinite(joint(t, k)) || joint(t, k) < 0.0) {
                throw std::invalid_argument("joint entries must be finite and non-negative");
            }
            total += joint(t, k);
        }
    }
    if (std::abs(total - 1.0) > sum_tolerance) {
        throw std::invalid_argument("joint must sum to 1");
    }
    joint_ = joint;
}

void GoalSabl::reset(const Eigen::Ref<const Eigen::VectorXd>& task_prior,
                     const Eigen::Ref<const Eigen::VectorXd>& strategy_prior)
{
    set_product(task_prior, strategy_prior);
}

void GoalSabl::set_tasks(TaskPolicies policies, std::vector<std::string> task_names,
                         const Eigen::Ref<const Eigen::VectorXd>& task_prior,
                         const Eigen::Ref<const Eigen::VectorXd>& strategy_prior)
{
    // Validate before changing anything, so a bad call leaves the learner intact.
    validate_distribution(task_prior, policies.size(), "task prior");
    validate_distribution(strategy_prior, strategies_.size(), "strategy prior");
    set_policies(std::move(policies), std::move(task_names));
    set_product(task_prior, strategy_prior);
}

StrategySet GoalSabl::strategy_distribution() const
{
    return StrategySet{strategies_, strategy_marginal()};
}

void GoalSabl::set_strategies(StrategySet set)
{
    validate(set);
    const Eigen::VectorXd p_task = task_marginal();
    set_strategy_list(std::move(set.strategies));
    set_product(p_task, set.prior);
}

StrategySet GoalSabl::drop_strategy(std::string_view name)
{
    StrategySet saved = strategy_distribution();
    const std::size_t gone = saved.index_of(name);
    if (saved.strategies.size() == 1) {
        throw std::invalid_argument("cannot drop the last feedback strategy");
    }
    StrategySet kept;
    double sum = 0.0;
    for (std::size_t k = 0; k < saved.strategies.size(); ++k) {
        if (k != gone) {
            kept.strategies.push_back(saved.strategies[k]);
            sum += saved.prior(static_cast<Index>(k));
        }
    }
    if (!(sum > 0.0)) {
        throw std::invalid_argument("the remaining feedback strategies have no probability");
    }
    kept.prior.resize(static_cast<Index>(kept.strategies.size()));
    Index j = 0;
    for (std::size_t k = 0; k < saved.strategies.size(); ++k) {
        if (k != gone) {
            kept.prior(j++) = saved.prior(static_cast<Index>(k)) / sum;
        }
    }
    set_strategies(std::move(kept));
    return saved;
}

} // namespace clicker::learner::sabl
