// One goal-directed SABL step on the largest 2015 environment ("Move the red
// bag to the blue room": 9 grounded tasks, 6 actions) with the real task
// policies (the 2015 planner emulation and the exact planner). The agent
// walks greedily from the start, back to the start every 40 steps, so the
// 2015 planners' caches behave as in a session.

#include "learner/burlap2015/burlap2015_task_policy.hpp"
#include "learner/cleanup/cleanup_world.hpp"
#include "learner/cleanup/goal_task.hpp"
#include "learner/cleanup/layout_json.hpp"
#include "learner/cleanup/state_space.hpp"
#include "learner/planning/environment_plans.hpp"
#include "learner/planning/exact_task_policy.hpp"
#include "learner/sabl/goal_sabl.hpp"
#include "learner/sabl/strategy_set.hpp"

#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using namespace clicker::learner;

cleanup::Environment largest_environment()
{
    const auto envs = cleanup::load_environments(std::filesystem::path(CLICKER_FIXTURES_DIR) / "lambdas-2015" /
                                                 "environments.json");
    for (const auto& e : envs) {
        if (e.command == "Move the red bag to the blue room") {
            return e;
        }
    }
    throw std::runtime_error("environment not found");
}

void walk(benchmark::State& state, const std::shared_ptr<const cleanup::StateSpace>& space, sabl::GoalSabl& g)
{
    const Eigen::VectorXd task_prior = g.task_marginal();
    const Eigen::VectorXd strategy_prior = g.strategy_marginal();
    Rng rng(3);
    std::uniform_int_distribution<int> pick_f(-1, 1);
    StateId s = space->start();
    std::size_t i = 0;
    for (auto _ : state) {
        const ActionId a = g.choose_action(s);
        g.update(s, a, static_cast<Feedback>(pick_f(rng)));
        Eigen::VectorXd p = g.action_distribution(s);
        benchmark::DoNotOptimize(p.data());
        const StateId next = space->next(s, a);
        s = next == cleanup::StateSpace::none ? s : next;
        if (++i % 40 == 0) {
            s = space->start();
            g.reset(task_prior, strategy_prior);
        }
    }
    state.counters["states"] = static_cast<double>(space->size());
}

void BM_GoalSablStepBurlap2015(benchmark::State& state)
{
    const cleanup::Environment env = largest_environment();
    auto space = std::make_shared<const cleanup::StateSpace>(cleanup::CleanupWorld(env.layout));
    const auto planner_world = burlap2015::planning_world(space->world());
    sabl::TaskPolicies policies;
    for (const auto& name : env.task_hypotheses) {
        policies.push_back(std::make_shared<burlap2015::Burlap2015TaskPolicy>(
            space, planner_world, cleanup::GoalTask::parse(env.layout, name), space->start()));
    }
    const auto n = static_cast<Eigen::Index>(policies.size());
    sabl::GoalSabl g(policies, env.task_hypotheses, Eigen::VectorXd::Constant(n, 1.0 / static_cast<double>(n)),
                     sabl::default_2015_strategies(), cleanup::num_actions, Rng(2));
    walk(state, space, g);
}
BENCHMARK(BM_GoalSablStepBurlap2015);

void BM_GoalSablStepExact(benchmark::State& state)
{
    const cleanup::Environment env = largest_environment();
    const planning::EnvironmentPlans plans(env.layout, env.task_hypotheses);
    sabl::TaskPolicies policies;
    for (std::size_t t = 0; t < plans.num_tasks(); ++t) {
        policies.push_back(std::make_shared<planning::ExactTaskPolicy>(plans.planner(t)));
    }
    const auto n = static_cast<Eigen::Index>(policies.size());
    sabl::GoalSabl g(policies, env.task_hypotheses, Eigen::VectorXd::Constant(n, 1.0 / static_cast<double>(n)),
                     sabl::default_2015_strategies(), cleanup::num_actions, Rng(2));
    walk(state, plans.space(), g);
}
BENCHMARK(BM_GoalSablStepExact);

} // namespace
