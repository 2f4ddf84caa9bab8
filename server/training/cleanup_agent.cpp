#include "server/training/cleanup_agent.hpp"

#include "learner/burlap2015/burlap2015_task_policy.hpp"
#include "learner/sabl/strategy_set.hpp"
#include "learner/speed/entropy.hpp"
#include "server/training/state_json.hpp"

#include <algorithm>
#include <stdexcept>

namespace clicker::training {

namespace lc = learner::cleanup;

namespace {

learner::sabl::StrategySet strategies_of(const LearnerSpec& spec)
{
    if (spec.strategies.empty()) {
        return learner::sabl::default_2015_strategies();
    }
    learner::sabl::StrategySet set;
    set.prior.resize(static_cast<Eigen::Index>(spec.strategies.size()));
    for (std::size_t i = 0; i < spec.strategies.size(); ++i) {
        const auto& s = spec.strategies[i];
        set.strategies.push_back(learner::FeedbackStrategy{s.name, s.mu_plus, s.mu_minus, s.epsilon});
        set.prior[static_cast<Eigen::Index>(i)] = s.prior;
    }
    return set;
}

Eigen::VectorXd task_prior_of(const LearnerSpec& spec, const std::vector<std::string>& tasks)
{
    const auto n = static_cast<Eigen::Index>(tasks.size());
    if (spec.task_prior != TaskPriorSource::given) {
        return Eigen::VectorXd::Constant(n, 1.0 / static_cast<double>(n));
    }
    Eigen::VectorXd prior(n);
    for (Eigen::Index i = 0; i < n; ++i) {
        const auto it = spec.task_prior_probabilities.find(tasks[static_cast<std::size_t>(i)]);
        if (it == spec.task_prior_probabilities.end()) {
            throw std::invalid_argument("the task prior has no probability for " + tasks[static_cast<std::size_t>(i)]);
        }
        prior[i] = it->second;
    }
    return prior;
}

} // namespace

CleanupAgent::CleanupAgent(const BlockSpec& spec, const lc::Environment& environment,
                           std::shared_ptr<const learner::planning::EnvironmentPlans> plans, std::uint64_t seed,
                           std::shared_ptr<learner::burlap2015::PlanMemo> memo)
    : entropy_base_(spec.speed.entropy), world_(environment.layout), plans_(std::move(plans)), positions_(world_.start())
{
    target_name_ = spec.target_task.empty() ? environment.true_task : spec.target_task;
    if (!target_name_.empty()) {
        target_ = lc::GoalTask::parse(environment.layout, target_name_);
    }
    if (spec.learner.kind == LearnerKind::scripted) {
        for (const auto& name : spec.learner.script) {
            const auto a = lc::parse_action(name);
            if (!a) {
                throw std::invalid_argument("unknown scripted action " + name);
            }
            script_.push_back(*a);
        }
        return;
    }
    if (spec.learner.kind != LearnerKind::goal_sabl) {
        throw std::invalid_argument(std::string("a live Cleanup session cannot run ") +
                                    learner_kind_name(spec.learner.kind));
    }
    if (!plans_) {
        throw std::invalid_argument("goal_sabl needs the environment's plans");
    }
    const auto& tasks = environment.task_hypotheses;
    learner::sabl::TaskPolicies policies;
    if (spec.learner.policy == PolicyMode::exact) {
        for (auto& p : plans_->make_policies()) {
            policies.push_back(std::shared_ptr<learner::sabl::TaskPolicy>(std::move(p)));
        }
    } else {
        // The 2015 planner emulation keeps a per-session plan cache, so each
        // session gets its own policies (still deterministic); only the
        // searches themselves are shared, through the memo.
        const auto planner_world = learner::burlap2015::planning_world(plans_->space()->world());
        for (const auto& t : tasks) {
            policies.push_back(std::make_shared<learner::burlap2015::Burlap2015TaskPolicy>(
                plans_->space(), planner_world, lc::GoalTask::parse(environment.layout, t), plans_->space()->start(), memo));
        }
    }
    sabl_ = std::make_unique<learner::sabl::GoalSabl>(std::move(policies), tasks, task_prior_of(spec.learner, tasks),
                                                      strategies_of(spec.learner), lc::num_actions,
                                                      learner::Rng(seed));
    state_ = plans_->space()->start();
    for (std::size_t i = 0; i < tasks.size(); ++i) {
        if (tasks[i] == target_name_) {
            target_index_ = i;
        }
    }
}

Choice CleanupAgent::choose()
{
    Choice c;
    if (sabl_) {
        c.distribution = sabl_->action_distribution(state_);
        c.num_applicable = plans_->space()->num_applicable(state_);
        c.entropy = learner::speed::action_entropy(c.distribution, c.num_applicable, entropy_base_);
        c.action = sabl_->choose_action(state_);
        return c;
    }
    // A scripted agent is certain: one-hot on its next action (noop where
    // the scripted one does not apply, so the script can never stall).
    learner::ActionId a = script_[static_cast<std::size_t>(steps_) % script_.size()];
    if (!world_.applicable(positions_, a)) {
        a = lc::id(lc::Action::noop);
    }
    c.action = a;
    c.distribution = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(lc::num_actions));
    c.distribution[static_cast<Eigen::Index>(a)] = 1.0;
    c.num_applicable = world_.applicable_actions(positions_).size();
    c.entropy = 0.0;
    return c;
}

void CleanupAgent::apply(learner::ActionId action)
{
    previous_state_ = state_;
    last_action_ = action;
    if (sabl_) {
        const auto next = plans_->space()->next(state_, action);
        if (next == lc::StateSpace::none) {
            throw std::logic_error("the learner chose an action that does not apply");
        }
        state_ = next;
        positions_ = plans_->space()->positions(state_);
    } else {
        positions_ = world_.apply(positions_, action);
    }
    ++steps_;
}

void CleanupAgent::credit(learner::Feedback feedback)
{
    if (sabl_) {
        sabl_->observe(learner::Transition{previous_state_, last_action_, state_, 0.0, false},
                       learner::HumanInput{feedback, std::nullopt});
    }
}

nlohmann::json CleanupAgent::environment_json() const
{
    nlohmann::json out = training::layout_json(world_.layout());
    out["domain"] = "cleanup";
    return out;
}

nlohmann::json CleanupAgent::state_json() const { return training::positions_json(positions_); }

nlohmann::json CleanupAgent::step_fields() const { return {{"state", state_json()}}; }

std::string CleanupAgent::action_name(learner::ActionId a) const { return std::string(lc::action_name(a)); }

std::optional<bool> CleanupAgent::optimal(learner::ActionId a) const
{
    if (!sabl_ || !target_index_) {
        return std::nullopt;
    }
    const auto best = plans_->planner(*target_index_)->optimal_actions(state_);
    return std::find(best.begin(), best.end(), a) != best.end();
}

std::string CleanupAgent::state_key() const
{
    if (sabl_) {
        return std::to_string(state_);
    }
    return training::positions_json(positions_).dump();
}

bool CleanupAgent::at_target_goal() const { return target_ && target_->satisfied(world_, positions_); }

bool CleanupAgent::learned() const { return sabl_ && target_index_ && sabl_->most_likely_task() == *target_index_; }

nlohmann::json CleanupAgent::beliefs() const
{
    if (!sabl_) {
        return nullptr;
    }
    nlohmann::json out = nlohmann::json::object();
    const Eigen::VectorXd m = sabl_->task_marginal();
    for (std::size_t i = 0; i < sabl_->task_names().size(); ++i) {
        out[sabl_->task_names()[i]] = m[static_cast<Eigen::Index>(i)];
    }
    return out;
}

nlohmann::json CleanupAgent::facts() const
{
    nlohmann::json out = nlohmann::json::object();
    if (!sabl_) {
        return out;
    }
    nlohmann::json strategies = nlohmann::json::object();
    const Eigen::VectorXd m = sabl_->strategy_marginal();
    for (std::size_t k = 0; k < sabl_->strategies().size(); ++k) {
        strategies[sabl_->strategies()[k].name] = m[static_cast<Eigen::Index>(k)];
    }
    out["strategy_beliefs"] = std::move(strategies);
    return out;
}

} // namespace clicker::training
