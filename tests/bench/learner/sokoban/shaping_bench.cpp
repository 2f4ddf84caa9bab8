// Raza et al.'s setting (shared/seeds/002, section 7.4) with a simulated
// trainer: Q-shaping on the study maze for a 200-step session, then the
// quality of the greedy policy it learned. Prints, per trainer and mode:
//   optimal_mass: mean over the 242 live states of the greedy policy's mass
//                 on optimal actions (ties split uniformly);
//   greedy_wins:  fraction of the 198 start states from which the greedy
//                 policy (first greedy action) wins within 50 moves.
// Both are averaged over 100 seeds. Timing rows are the cost of the world
// construction (exact solver) and of one learner step.

#include "learner/shaping/q_shaping.hpp"
#include "learner/sokoban/raza_layout.hpp"
#include "learner/sokoban/world.hpp"

#include <benchmark/benchmark.h>

#include <random>

using namespace clicker::learner;
using namespace clicker::learner::sokoban;

namespace {

struct TrainerModel {
    double feedback_rate; // P(input on a step)
    double correct_rate;  // P(the input is the oracle's)
};

HumanInput trainer_input(const World& w, StateId s, ActionId taken, shaping::Mode mode, const TrainerModel& m,
                         Rng& rng)
{
    std::uniform_real_distribution<double> u(0.0, 1.0);
    if (w.is_terminal(s) || u(rng) >= m.feedback_rate)
        return {}; // the paper does not score exit steps; the trainer stays silent there
    const bool correct = u(rng) < m.correct_rate;
    if (mode == shaping::Mode::sfra) {
        const bool reward = w.is_optimal(s, taken) == correct;
        return HumanInput{reward ? Feedback::reward : Feedback::punish, std::nullopt};
    }
    std::vector<ActionId> pool;
    for (ActionId a = 0; a < 4; ++a)
        if (w.is_optimal(s, a) == correct)
            pool.push_back(a);
    return HumanInput{Feedback::none, shaping::uniform_pick(pool, rng)};
}

struct Quality {
    double optimal_mass = 0.0;
    double greedy_wins = 0.0;
};

Quality greedy_quality(const World& w, const shaping::QShaping& q)
{
    Quality out;
    int live = 0;
    for (StateId s = 0; s < w.num_states(); ++s) {
        if (w.is_terminal(s))
            continue;
        ++live;
        const std::vector<ActionId> best = q.actions().argmax(s, q.q_table().row(static_cast<Eigen::Index>(s)).transpose());
        double mass = 0.0;
        for (const ActionId a : best)
            mass += w.is_optimal(s, a) ? 1.0 / static_cast<double>(best.size()) : 0.0;
        out.optimal_mass += mass;
    }
    out.optimal_mass /= live;
    int starts = 0;
    int wins = 0;
    for (const Cell b : w.layout().box_starts) {
        for (std::size_t i = 0; i < w.num_cells(); ++i) {
            if (w.cell(i) == b)
                continue;
            ++starts;
            StateId s = w.state(w.cell(i), b);
            for (int k = 0; k < 50 && !w.is_terminal(s); ++k) {
                const std::vector<ActionId> best =
                    q.actions().argmax(s, q.q_table().row(static_cast<Eigen::Index>(s)).transpose());
                s = w.move(s, best.front());
            }
            wins += w.status(s) == Status::win ? 1 : 0;
        }
    }
    out.greedy_wins = static_cast<double>(wins) / starts;
    return out;
}

Quality run_session(const World& w, shaping::Mode mode, const TrainerModel& m, std::uint64_t seed, int steps)
{
    shaping::QShaping q(shaping::ActionTable(applicable_table(w), World::num_actions()),
                        shaping::QShapingConfig{mode, 0.1, 0.9, 0.5}, Rng(seed));
    Rng env(seed ^ 0x9e3779b97f4a7c15ULL);
    StateId s = w.sample_start(env);
    for (int t = 0; t < steps; ++t) {
        const ActionId a = q.choose_action(s);
        // SfAA asks before the agent acts, SfRA after; the input is the same function of (s, a).
        const HumanInput in = trainer_input(w, s, a, mode, m, env);
        const Transition step = w.step(s, a);
        q.observe(step, in);
        s = step.terminal ? w.sample_start(env) : step.next_state;
    }
    return greedy_quality(w, q);
}

void session_quality(benchmark::State& state, shaping::Mode mode, TrainerModel m)
{
    const World w(raza_layout());
    const int steps = static_cast<int>(state.range(0));
    Quality total;
    const int seeds = 100;
    for (auto _ : state) {
        total = {};
        for (int seed = 1; seed <= seeds; ++seed) {
            const Quality qy = run_session(w, mode, m, static_cast<std::uint64_t>(seed), steps);
            total.optimal_mass += qy.optimal_mass / seeds;
            total.greedy_wins += qy.greedy_wins / seeds;
        }
    }
    state.counters["optimal_mass"] = total.optimal_mass;
    state.counters["greedy_wins"] = total.greedy_wins;
}

constexpr TrainerModel oracle{1.0, 1.0};
// Table 2 of the paper: about 80% of steps had input; 82% of SfRA and 89% of SfAA inputs were correct.
constexpr TrainerModel paper_sfra{0.8, 0.82};
constexpr TrainerModel paper_sfaa{0.8, 0.89};
constexpr TrainerModel silent{0.0, 1.0};

void BM_WorldConstruction(benchmark::State& state)
{
    const Layout layout = raza_layout();
    for (auto _ : state)
        benchmark::DoNotOptimize(World(layout));
}

void BM_QShapingStep(benchmark::State& state)
{
    const World w(raza_layout());
    shaping::QShaping q(shaping::ActionTable(applicable_table(w), World::num_actions()), shaping::QShapingConfig{},
                        Rng(1));
    Rng env(2);
    StateId s = w.sample_start(env);
    for (auto _ : state) {
        const ActionId a = q.choose_action(s);
        const Transition step = w.step(s, a);
        q.observe(step, HumanInput{Feedback::reward, std::nullopt});
        s = step.terminal ? w.sample_start(env) : step.next_state;
    }
}

} // namespace

BENCHMARK(BM_WorldConstruction);
BENCHMARK(BM_QShapingStep);
BENCHMARK_CAPTURE(session_quality, sfra_oracle, shaping::Mode::sfra, oracle)->Arg(200)->Arg(2000)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(session_quality, sfaa_oracle, shaping::Mode::sfaa, oracle)->Arg(200)->Arg(2000)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(session_quality, sfra_paper_rates, shaping::Mode::sfra, paper_sfra)->Arg(200)->Arg(2000)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(session_quality, sfaa_paper_rates, shaping::Mode::sfaa, paper_sfaa)->Arg(200)->Arg(2000)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(session_quality, no_trainer, shaping::Mode::sfra, silent)->Arg(200)->Arg(2000)->Iterations(1)->Unit(benchmark::kMillisecond);
