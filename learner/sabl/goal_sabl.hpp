#pragma once
// Goal-directed SABL (MacGlashan et al.'s SABLAgent, as the 2015 logs show
// it): the hypotheses are grounded tasks t, each with its planner policy
// pi_t, crossed with feedback strategies k. The joint posterior P(t, k) is
// kept exactly (not as two factored marginals) and updated in plain
// probability space, in the Java code's order of operations, so a replay of
// the 2015 logs reproduces the logged beliefs to the last few ulps.

#include "learner/core/learner.hpp"
#include "learner/core/types.hpp"
#include "learner/sabl/strategy_set.hpp"
#include "learner/sabl/task_policy.hpp"

#include <Eigen/Core>

#include <array>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace clicker::learner::sabl {

using TaskPolicies = std::vector<std::shared_ptr<TaskPolicy>>;

class GoalSabl final : public Learner {
public:
    // One policy and one name per task; task_prior has one entry per task,
    // the joint starts as task_prior x strategies.prior. Throws
    // std::invalid_argument on empty or mismatched inputs, null policies,
    // priors that are negative or do not sum to 1 (within 1e-6), or
    // num_actions == 0.
    GoalSabl(TaskPolicies policies, std::vector<std::string> task_names,
             const Eigen::Ref<const Eigen::VectorXd>& task_prior, StrategySet strategies,
             std::size_t num_actions, Rng rng);

    // --- Learner ---
    [[nodiscard]] std::size_t num_actions() const override { return num_actions_; }
    // pi_{t*}(s) for the first task t* with the largest marginal; greedy.
    ActionId choose_action(StateId s) override;
    // Uses step.state, step.action and input.feedback (a suggested action is ignored).
    void observe(const Transition& step, const HumanInput& input) override;
    // sum_t pi_t(a|s) P(t|F).
    [[nodiscard]] Eigen::VectorXd action_distribution(StateId s) const override;

    // The Bayes step for feedback f on action a in s: for each task t (outer)
    // and strategy k (inner), P(t,k) <- P(t,k) L_k(f | right_t), then every
    // entry is divided by the running sum. If that sum is 0, subnormal or not
    // finite the step is redone in log space (log-sum-exp), which rescues
    // posteriors whose entries are all tiny; if every hypothesis gives the
    // event probability 0, the posterior is left unchanged.
    void update(StateId s, ActionId a, Feedback f);

    // The index of the first task with the largest marginal.
    [[nodiscard]] std::size_t most_likely_task() const;
    // P(t | F), summed over strategies in order.
    [[nodiscard]] Eigen::VectorXd task_marginal() const;
    // P(k | F), summed over tasks in order.
    [[nodiscard]] Eigen::VectorXd strategy_marginal() const;
    // P(t, k | F): rows are tasks, columns strategies.
    [[nodiscard]] const Eigen::MatrixXd& joint() const { return joint_; }
    // Replaces the joint (tasks x strategies, non-negative, sums to 1 within 1e-6).
    void set_joint(const Eigen::Ref<const Eigen::MatrixXd>& joint);

    // Joint <- task_prior x strategy_prior; keeps policies and strategies.
    void reset(const Eigen::Ref<const Eigen::VectorXd>& task_prior,
               const Eigen::Ref<const Eigen::VectorXd>& strategy_prior);
    // A new command: new tasks and policies, joint <- task_prior x strategy_prior.
    void set_tasks(TaskPolicies policies, std::vector<std::string> task_names,
                   const Eigen::Ref<const Eigen::VectorXd>& task_prior,
                   const Eigen::Ref<const Eigen::VectorXd>& strategy_prior);

    // The strategies with their current marginals as the prior (what the
    // 2015 code saved before dropping a strategy).
    [[nodiscard]] StrategySet strategy_distribution() const;
    // Replaces the strategies; joint <- task_marginal() x set.prior (the
    // task posterior becomes the prior, as SABLAgent did when it changed
    // strategies).
    void set_strategies(StrategySet set);
    // Removes the named strategy: the others' marginals are divided by their
    // sum and the joint is rebuilt as task_marginal() x those. Returns the
    // full distribution from before the drop, for restore_strategies().
    // Throws std::invalid_argument if name is unknown or the last strategy.
    StrategySet drop_strategy(std::string_view name);
    // Brings back a distribution saved by drop_strategy(): the same as
    // set_strategies(saved). (In 2015 a new command followed, so callers
    // normally call set_tasks() or reset() next.)
    void restore_strategies(const StrategySet& saved) { set_strategies(saved); }

    [[nodiscard]] std::size_t num_tasks() const { return policies_.size(); }
    [[nodiscard]] std::size_t num_strategies() const { return strategies_.size(); }
    [[nodiscard]] const std::vector<std::string>& task_names() const { return task_names_; }
    [[nodiscard]] const TaskPolicies& policies() const { return policies_; }
    [[nodiscard]] const std::vector<FeedbackStrategy>& strategies() const { return strategies_; }

private:
    void set_policies(TaskPolicies policies, std::vector<std::string> task_names);
    void set_strategy_list(std::vector<FeedbackStrategy> strategies);
    void set_product(const Eigen::Ref<const Eigen::VectorXd>& task_prior,
                     const Eigen::Ref<const Eigen::VectorXd>& strategy_prior);
    void update_in_log_space(const std::vector<char>& right, std::size_t f_index);

    TaskPolicies policies_;
    std::vector<std::string> task_names_;
    std::vector<FeedbackStrategy> strategies_;
    // likelihood_[k][f][right]: L_k(f | right) with f = -1, 0, +1 at 0, 1, 2.
    std::vector<std::array<std::array<double, 2>, 3>> likelihood_;
    Eigen::MatrixXd joint_;
    std::size_t num_actions_;
    Rng rng_;
    // Scratch kept between steps so an update allocates nothing.
    std::vector<char> right_;
    Eigen::MatrixXd scratch_;
};

} // namespace clicker::learner::sabl
