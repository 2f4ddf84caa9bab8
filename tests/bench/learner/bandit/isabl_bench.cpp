// I-SABL on the chase task (12 observations x 4 actions): one EM pass
// (random start until lambda settles) over a history of simulated events,
// and one full observe() step (record + EM).

#include "learner/bandit/contextual_sabl.hpp"
#include "learner/bandit/isabl.hpp"
#include "learner/chase/chase_task.hpp"
#include "learner/trainers/loftin_trainer.hpp"

#include <benchmark/benchmark.h>

namespace {

using namespace clicker::learner;

// A learner that has seen `events` steps of an R+/P- trainer.
bandit::ISabl trained_isabl(std::size_t events)
{
    bandit::ISabl s(chase::num_observations, chase::num_actions, bandit::IsablOptions{}, Rng(1));
    trainers::LoftinTrainer trainer(&chase::ChaseTask::is_right, FeedbackStrategy{"R+/P-", 0.1, 0.9, 0.1},
                                    trainers::ResponseDelay::gamma(), Rng(2));
    chase::ChaseTask task(Rng(3));
    Rng explore(4);
    for (std::size_t i = 0; i < events; ++i) {
        // Actions drawn at random so the history does not depend on EM.
        std::uniform_int_distribution<ActionId> pick(0, chase::num_actions - 1);
        const Transition t = task.step(pick(explore));
        s.record(t.state, t.action, trainer.respond(t.state, t.action).feedback);
    }
    return s;
}

void BM_IsablEmPass(benchmark::State& state)
{
    bandit::ISabl s = trained_isabl(static_cast<std::size_t>(state.range(0)));
    std::size_t iterations = 0;
    for (auto _ : state) {
        iterations += s.run_em();
        benchmark::DoNotOptimize(s.policy().data());
    }
    state.counters["em_iterations"] =
        benchmark::Counter(static_cast<double>(iterations), benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_IsablEmPass)->Arg(100)->Arg(300)->Arg(1000);

void BM_IsablObserve(benchmark::State& state)
{
    bandit::ISabl s = trained_isabl(300);
    std::size_t i = 0;
    for (auto _ : state) {
        const Transition t{i % chase::num_observations, i % chase::num_actions, 0, 0.0, false};
        s.observe(t, HumanInput{static_cast<Feedback>(static_cast<int>(i % 3) - 1), std::nullopt});
        benchmark::DoNotOptimize(s.policy().data());
        ++i;
    }
}
BENCHMARK(BM_IsablObserve);

void BM_ContextualSablStep(benchmark::State& state)
{
    bandit::ContextualSabl s(chase::num_observations, chase::num_actions, FeedbackStrategy{"k", 0.1, 0.9, 0.1}, 0.2,
                             Rng(1));
    std::size_t i = 0;
    for (auto _ : state) {
        const StateId o = i % chase::num_observations;
        const ActionId a = s.choose_action(o);
        s.update(o, a, static_cast<Feedback>(static_cast<int>(i % 3) - 1));
        Eigen::VectorXd p = s.action_distribution(o);
        benchmark::DoNotOptimize(p.data());
        ++i;
    }
}
BENCHMARK(BM_ContextualSablStep);

} // namespace
