#include "learner/bandit/isabl.hpp"
#include "learner/chase/chase_task.hpp"
#include "learner/trainers/loftin_trainer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace clicker::learner::bandit {
namespace {

struct Ev {
    StateId o;
    ActionId a;
    Feedback f;
};

// E_w[log(p0 right / p0 wrong)] for a labelled data set, straight from the
// definition (plain probabilities; the counts are small).
double brute_force_silence_weight(double eps, double n_pos, double n_neg, double n0c, double n0w)
{
    double z = 0.0;
    double e = 0.0;
    for (int i = 0; i < 10; ++i) {
        for (int j = 0; j < 10; ++j) {
            const double mp = (i == 0 && j == 0) ? 0.01 : i * 0.1;
            const double mm = (i == 0 && j == 0) ? 0.01 : j * 0.1;
            const double pc = (1 - eps) * mp + eps * mm;
            const double pw = eps * mp + (1 - eps) * mm;
            const double w = std::pow(1 - mp, n_pos) * std::pow(1 - mm, n_neg) * std::pow(pc, n0c) * std::pow(pw, n0w);
            z += w;
            e += w * std::log(pc / pw);
        }
    }
    return e / z;
}

TEST(ISabl, EStepAndMStepByHand)
{
    IsablOptions opt;
    opt.trainer_epsilon = 0.1;
    ISabl s(2, 2, opt, Rng(3));
    const std::vector<Ev> events{{0, 0, Feedback::reward}, {0, 0, Feedback::reward}, {0, 1, Feedback::none},
                                 {1, 0, Feedback::punish}, {1, 0, Feedback::none},   {1, 0, Feedback::none}};
    for (const Ev& e : events) {
        s.record(e.o, e.a, e.f);
    }
    const std::size_t iterations = s.run_em();
    EXPECT_GE(iterations, 1u);
    EXPECT_LE(iterations, opt.max_iterations);
    const std::vector<ActionId>& lambda = s.policy();
    double n0c = 0.0;
    double n0w = 0.0;
    for (const Ev& e : events) {
        if (e.f == Feedback::none) {
            (lambda[e.o] == e.a ? n0c : n0w) += 1.0;
        }
    }
    const double weight = brute_force_silence_weight(0.1, 2, 1, n0c, n0w);
    EXPECT_NEAR(s.silence_weight(), weight, 1e-12);
    // lambda is a fixed point of the M-step: score = (n+ - n-) log 9 + n0 weight.
    const double l9 = std::log(9.0);
    const double s00 = 2 * l9, s01 = weight;
    const double s10 = -l9 + 2 * weight, s11 = 0.0;
    EXPECT_EQ(lambda[0], s00 > s01 ? 0u : 1u);
    EXPECT_EQ(lambda[1], s10 > s11 ? 0u : 1u);
    EXPECT_EQ(lambda[0], 0u); // two rewards
    EXPECT_NEAR(s.action_distribution(0).sum(), 1.0, 1e-14);
    EXPECT_GT(s.action_distribution(0)(0), 0.5);
}

// Rewards everywhere for the right actions and silence for the wrong ones
// (an R+/P- trainer) make silence evidence of a wrong action; the opposite
// (R-/P+) makes it evidence of a right one.
TEST(ISabl, SilenceIsReadThroughTheInferredStrategy)
{
    for (const bool reward_trainer : {true, false}) {
        ISabl s(5, 2, IsablOptions{}, Rng(11));
        for (StateId o = 1; o < 5; ++o) {
            for (int i = 0; i < 6; ++i) {
                if (reward_trainer) {
                    s.record(o, 0, Feedback::reward);
                    s.record(o, 1, Feedback::none);
                } else {
                    s.record(o, 0, Feedback::none);
                    s.record(o, 1, Feedback::punish);
                }
            }
        }
        // Observation 0: action 0 met only silence, action 1 never tried.
        for (int i = 0; i < 3; ++i) {
            s.record(0, 0, Feedback::none);
        }
        s.run_em();
        for (StateId o = 1; o < 5; ++o) {
            EXPECT_EQ(s.policy()[o], 0u);
        }
        if (reward_trainer) {
            EXPECT_LT(s.silence_weight(), 0.0);
            EXPECT_LT(s.mu_plus_estimate(), s.mu_minus_estimate());
            EXPECT_EQ(s.policy()[0], 1u);
            EXPECT_LT(s.action_distribution(0)(0), 0.5);
        } else {
            EXPECT_GT(s.silence_weight(), 0.0);
            EXPECT_GT(s.mu_plus_estimate(), s.mu_minus_estimate());
            EXPECT_EQ(s.policy()[0], 0u);
            EXPECT_GT(s.action_distribution(0)(0), 0.5);
        }
    }
}

TEST(ISabl, WindowForgetsOldSilence)
{
    IsablOptions windowed;
    windowed.window = 2;
    ISabl w(2, 2, windowed, Rng(1));
    ISabl plain(2, 2, IsablOptions{}, Rng(1));
    w.record(0, 0, Feedback::none); // falls out of the window
    w.record(1, 1, Feedback::reward);
    w.record(1, 1, Feedback::reward);
    plain.record(1, 1, Feedback::reward);
    plain.record(1, 1, Feedback::reward);
    w.run_em();
    plain.run_em();
    EXPECT_NEAR(w.silence_weight(), plain.silence_weight(), 1e-15);
    EXPECT_EQ(w.num_events(), 3u);
    // Rewards are not windowed: a third one still counts.
    w.record(1, 1, Feedback::reward);
    plain.record(1, 1, Feedback::reward);
    w.run_em();
    plain.run_em();
    EXPECT_NEAR(w.silence_weight(), plain.silence_weight(), 1e-15);
    IsablOptions bad;
    bad.window = 0;
    EXPECT_THROW(ISabl(2, 2, bad, Rng(1)), std::invalid_argument);
    bad = IsablOptions{};
    bad.trainer_epsilon = 0.0;
    EXPECT_THROW(ISabl(2, 2, bad, Rng(1)), std::invalid_argument);
}

struct Case {
    const char* name;
    double mu_plus;
    double mu_minus;
    int max_steps;
};

// I-SABL learns the chase task from simulated trainers of every strategy,
// with trainer error 0.1, within a bounded number of steps (fixed seeds).
TEST(ISabl, LearnsTheChaseTaskFromEveryStrategy)
{
    const Case cases[] = {
        {"R+/P+", 0.1, 0.1, 300},
        {"R+/P-", 0.1, 0.9, 500},
        {"R-/P+", 0.9, 0.1, 500},
        {"R-/P-", 0.6, 0.6, 800},
    };
    const std::vector<ActionId> target = chase::target_policy();
    for (const Case& c : cases) {
        for (std::uint64_t seed = 1; seed <= 3; ++seed) {
            ISabl s(chase::num_observations, chase::num_actions, IsablOptions{}, Rng(seed));
            trainers::LoftinTrainer trainer(&chase::ChaseTask::is_right,
                                            FeedbackStrategy{c.name, c.mu_plus, c.mu_minus, 0.1},
                                            trainers::ResponseDelay::gamma(), Rng(100 + seed));
            chase::ChaseTask task(Rng(200 + seed));
            int learned_at = -1;
            for (int step = 0; step < c.max_steps; ++step) {
                const Transition t = task.step(s.choose_action(task.current()));
                s.observe(t, HumanInput{trainer.respond(t.state, t.action).feedback, std::nullopt});
                if (s.policy() == target) {
                    learned_at = step + 1;
                    break;
                }
            }
            EXPECT_GT(learned_at, 0) << c.name << " seed " << seed;
            RecordProperty(std::string(c.name) + "_seed" + std::to_string(seed), learned_at);
        }
    }
}

TEST(ISabl, DeterministicForASeed)
{
    ISabl a(chase::num_observations, chase::num_actions, IsablOptions{}, Rng(8));
    ISabl b(chase::num_observations, chase::num_actions, IsablOptions{}, Rng(8));
    chase::ChaseTask ta(Rng(1));
    chase::ChaseTask tb(Rng(1));
    for (int i = 0; i < 200; ++i) {
        const Transition x = ta.step(a.choose_action(ta.current()));
        const Transition y = tb.step(b.choose_action(tb.current()));
        ASSERT_EQ(x.action, y.action);
        const Feedback f = (i % 3 == 0) ? Feedback::reward : Feedback::none;
        a.observe(x, HumanInput{f, std::nullopt});
        b.observe(y, HumanInput{f, std::nullopt});
    }
    EXPECT_EQ(a.policy(), b.policy());
    EXPECT_EQ(a.silence_weight(), b.silence_weight());
}

} // namespace
} // namespace clicker::learner::bandit
