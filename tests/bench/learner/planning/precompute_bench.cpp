// What the server pays once per environment (EnvironmentPlans: the state
// space, its reverse graph and the exact distances of every task
// hypothesis), with states, tasks and the bytes kept as counters; and the
// per-step cost of the exact task policy.

#include "learner/cleanup/goal_task.hpp"
#include "learner/cleanup/layout_json.hpp"
#include "learner/cleanup/state_space.hpp"
#include "learner/planning/environment_plans.hpp"
#include "learner/planning/exact_planner.hpp"
#include "learner/planning/exact_task_policy.hpp"

#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>

namespace {

using namespace clicker::learner;

const std::vector<cleanup::Environment>& environments()
{
    static const auto envs = cleanup::load_environments(std::filesystem::path(CLICKER_FIXTURES_DIR) /
                                                        "lambdas-2015" / "environments.json");
    return envs;
}

void BM_PrecomputeEnvironment(benchmark::State& state)
{
    const auto& env = environments().at(static_cast<std::size_t>(state.range(0)));
    std::size_t states = 0;
    std::size_t tasks = 0;
    std::size_t space_bytes = 0;
    std::size_t kept_bytes = 0;
    for (auto _ : state) {
        const planning::EnvironmentPlans plans(env.layout, env.task_hypotheses);
        states = plans.space()->size();
        tasks = plans.num_tasks();
        space_bytes = plans.space()->memory_bytes();
        kept_bytes = plans.memory_bytes();
        benchmark::DoNotOptimize(kept_bytes);
    }
    state.SetLabel(env.command);
    state.counters["states"] = static_cast<double>(states);
    state.counters["tasks"] = static_cast<double>(tasks);
    state.counters["space_MB"] = static_cast<double>(space_bytes) / 1e6;
    state.counters["distances_MB"] = static_cast<double>(kept_bytes - space_bytes) / 1e6;
    state.counters["kept_MB"] = static_cast<double>(kept_bytes) / 1e6;
}
BENCHMARK(BM_PrecomputeEnvironment)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);

void BM_ExactTaskPolicyStep(benchmark::State& state)
{
    const auto& env = environments().at(2);
    auto space = std::make_shared<const cleanup::StateSpace>(cleanup::CleanupWorld(env.layout));
    auto planner = std::make_shared<const planning::ExactPlanner>(
        space, cleanup::GoalTask::parse(env.layout, env.true_task));
    planning::ExactTaskPolicy policy(planner);
    Rng rng(1);
    StateId s = space->start();
    for (auto _ : state) {
        const ActionId a = policy.act(s, rng);
        benchmark::DoNotOptimize(policy.distribution(s));
        benchmark::DoNotOptimize(policy.is_right(s, a));
        s = space->next(s, a);
        if (planner->is_goal(s)) {
            s = space->start();
        }
    }
}
BENCHMARK(BM_ExactTaskPolicyStep);

} // namespace
