// State-space enumeration of the four 2015 environments: build time, states
// and bytes per environment (counters), and the cost of one world step.

#include "learner/cleanup/layout_json.hpp"
#include "learner/cleanup/state_space.hpp"

#include <benchmark/benchmark.h>

#include <filesystem>

namespace {

using namespace clicker::learner;

const std::vector<cleanup::Environment>& environments()
{
    static const auto envs = cleanup::load_environments(std::filesystem::path(CLICKER_FIXTURES_DIR) /
                                                        "lambdas-2015" / "environments.json");
    return envs;
}

void BM_StateSpaceBuild(benchmark::State& state)
{
    const auto& env = environments().at(static_cast<std::size_t>(state.range(0)));
    std::size_t states = 0;
    std::size_t bytes = 0;
    for (auto _ : state) {
        const cleanup::StateSpace space{cleanup::CleanupWorld(env.layout)};
        states = space.size();
        bytes = space.memory_bytes();
        benchmark::DoNotOptimize(states);
    }
    state.SetLabel(env.command);
    state.counters["states"] = static_cast<double>(states);
    state.counters["bytes"] = static_cast<double>(bytes);
    state.counters["bytes_per_state"] = static_cast<double>(bytes) / static_cast<double>(states);
}
BENCHMARK(BM_StateSpaceBuild)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);

void BM_WorldApply(benchmark::State& state)
{
    const cleanup::CleanupWorld world(environments().at(2).layout);
    cleanup::Positions p = world.start();
    ActionId a = 0;
    for (auto _ : state) {
        p = world.apply(p, a % 4);
        a = a * 7 + 3;
        benchmark::DoNotOptimize(p);
    }
}
BENCHMARK(BM_WorldApply);

} // namespace
