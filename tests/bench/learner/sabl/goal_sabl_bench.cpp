// One goal-directed SABL step (update + choose_action + action_distribution)
// on the size of the largest 2015 environment ("Move the red bag to the blue
// room": 9 grounded tasks, 6 actions, 3 strategies). The task policies are
// lookup tables over a state space of the same order as that world's, so
// the number measures the learner, not a planner.

#include "learner/sabl/goal_sabl.hpp"
#include "learner/sabl/strategy_set.hpp"

#include <benchmark/benchmark.h>

#include <memory>
#include <random>
#include <vector>

namespace {

using namespace clicker::learner;

constexpr std::size_t num_actions = 6;

class TablePolicy final : public sabl::TaskPolicy {
public:
    TablePolicy(std::size_t states, Rng& rng) : action_(states)
    {
        std::uniform_int_distribution<ActionId> pick(0, num_actions - 1);
        for (auto& a : action_) {
            a = pick(rng);
        }
    }
    Eigen::VectorXd distribution(StateId s) override
    {
        Eigen::VectorXd p = Eigen::VectorXd::Zero(num_actions);
        p(static_cast<Eigen::Index>(action_[s])) = 1.0;
        return p;
    }
    bool is_right(StateId s, ActionId a) override { return action_[s] == a; }
    ActionId act(StateId s, Rng&) override { return action_[s]; }

private:
    std::vector<ActionId> action_;
};

void BM_GoalSablStep(benchmark::State& state)
{
    const auto tasks = static_cast<std::size_t>(state.range(0));
    const std::size_t states = 200000;
    Rng rng(1);
    sabl::TaskPolicies policies;
    std::vector<std::string> names;
    for (std::size_t t = 0; t < tasks; ++t) {
        policies.push_back(std::make_shared<TablePolicy>(states, rng));
        names.push_back("task" + std::to_string(t));
    }
    const Eigen::VectorXd prior = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(tasks), 1.0 / tasks);
    sabl::GoalSabl g(policies, names, prior, sabl::default_2015_strategies(), num_actions, Rng(2));

    std::vector<StateId> visits(4096);
    std::vector<Feedback> feedback(4096);
    std::uniform_int_distribution<StateId> pick_state(0, states - 1);
    std::uniform_int_distribution<int> pick_f(-1, 1);
    for (std::size_t i = 0; i < visits.size(); ++i) {
        visits[i] = pick_state(rng);
        feedback[i] = static_cast<Feedback>(pick_f(rng));
    }
    std::size_t i = 0;
    for (auto _ : state) {
        const StateId s = visits[i % visits.size()];
        const ActionId a = g.choose_action(s);
        g.update(s, a, feedback[i % feedback.size()]);
        Eigen::VectorXd p = g.action_distribution(s);
        benchmark::DoNotOptimize(p.data());
        ++i;
        if (i % 64 == 0) {
            g.reset(prior, sabl::default_2015_strategies().prior); // keep the joint away from a point mass
        }
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_GoalSablStep)->Arg(2)->Arg(6)->Arg(9);

void BM_GoalSablUpdateOnly(benchmark::State& state)
{
    Rng rng(1);
    const std::size_t states = 200000;
    sabl::TaskPolicies policies;
    std::vector<std::string> names;
    for (std::size_t t = 0; t < 9; ++t) {
        policies.push_back(std::make_shared<TablePolicy>(states, rng));
        names.push_back("task" + std::to_string(t));
    }
    const Eigen::VectorXd prior = Eigen::VectorXd::Constant(9, 1.0 / 9);
    sabl::GoalSabl g(policies, names, prior, sabl::default_2015_strategies(), num_actions, Rng(2));
    std::size_t i = 0;
    for (auto _ : state) {
        g.update(i % states, i % num_actions, static_cast<Feedback>(static_cast<int>(i % 3) - 1));
        benchmark::DoNotOptimize(g.joint().data());
        ++i;
    }
}
BENCHMARK(BM_GoalSablUpdateOnly);

} // namespace
