#include "learner/core/feedback_model.hpp"
#include "learner/trainers/action_assignment_trainer.hpp"
#include "learner/trainers/loftin_trainer.hpp"
#include "learner/trainers/response_delay.hpp"
#include "learner/trainers/right_actions.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <stdexcept>

namespace clicker::learner::trainers {
namespace {

// Tolerance for an observed frequency: 5 standard deviations of Binomial(n, p) / n.
double tol(double p, int n) { return 5.0 * std::sqrt(p * (1.0 - p) / n); }

TEST(RightActions, SetsAndPolicies)
{
    const RightActionTest sets = right_action_sets({{0, 2}, {}, {1}});
    EXPECT_TRUE(sets(0, 2));
    EXPECT_FALSE(sets(0, 1));
    EXPECT_FALSE(sets(1, 0));
    EXPECT_THROW((void)sets(3, 0), std::out_of_range);
    const RightActionTest pol = right_action_policy({3, 1});
    EXPECT_TRUE(pol(0, 3));
    EXPECT_FALSE(pol(1, 3));
    EXPECT_EQ(right_actions_in(sets, 0, 4), (std::vector<ActionId>{0, 2}));
}

struct Freq {
    int plus = 0;
    int minus = 0;
    int none = 0;
};

Freq sample(LoftinTrainer& t, StateId s, ActionId a, int n)
{
    Freq f;
    for (int i = 0; i < n; ++i) {
        const TrainerResponse r = t.respond(s, a);
        switch (r.feedback) {
        case Feedback::reward: ++f.plus; break;
        case Feedback::punish: ++f.minus; break;
        case Feedback::none: ++f.none; break;
        }
        EXPECT_EQ(r.delay.has_value(), r.feedback != Feedback::none);
    }
    return f;
}

TEST(LoftinTrainer, FeedbackFrequenciesMatchTheModel)
{
    const FeedbackStrategy k{"test", 0.3, 0.6, 0.1};
    LoftinTrainer t(right_action_policy({1}), k, ResponseDelay::gamma(), Rng(17));
    constexpr int n = 100000;
    for (const bool right : {true, false}) {
        const Freq f = sample(t, 0, right ? 1 : 0, n);
        const double pp = feedback_likelihood(k, Feedback::reward, right);
        const double pm = feedback_likelihood(k, Feedback::punish, right);
        const double p0 = feedback_likelihood(k, Feedback::none, right);
        EXPECT_NEAR(static_cast<double>(f.plus) / n, pp, tol(pp, n));
        EXPECT_NEAR(static_cast<double>(f.minus) / n, pm, tol(pm, n));
        EXPECT_NEAR(static_cast<double>(f.none) / n, p0, tol(p0, n));
    }
    // By hand: right 0.63 / 0.04 / 0.33, wrong 0.07 / 0.36 / 0.57.
    EXPECT_NEAR(feedback_likelihood(k, Feedback::reward, true), 0.63, 1e-12);
    EXPECT_NEAR(feedback_likelihood(k, Feedback::punish, false), 0.36, 1e-12);
    EXPECT_EQ(t.responses(), 2u * n);
}

TEST(LoftinTrainer, JudgementIsFlippedWithEpsilon)
{
    LoftinTrainer t(right_action_policy({0}), FeedbackStrategy{"e", 0.0, 0.0, 0.25}, ResponseDelay::gamma(), Rng(3));
    constexpr int n = 50000;
    int flipped = 0;
    for (int i = 0; i < n; ++i) {
        const TrainerResponse r = t.respond(0, 0);
        flipped += r.judged_right ? 0 : 1;
        // mu = 0: every judgement is pressed, and the press follows it.
        EXPECT_EQ(r.feedback, r.judged_right ? Feedback::reward : Feedback::punish);
    }
    EXPECT_NEAR(static_cast<double>(flipped) / n, 0.25, tol(0.25, n));
}

TEST(LoftinTrainer, StrategySwitchesOnSchedule)
{
    const FeedbackStrategy rp{"R+/P+", 0.0, 0.0, 0.0};
    const FeedbackStrategy silent{"R-/P-", 1.0, 1.0, 0.0};
    LoftinTrainer t(right_action_policy({0}), rp, ResponseDelay::uniform(0.5, 0.5), Rng(1),
                    {StrategySwitch{3, silent}, StrategySwitch{5, rp}});
    const std::array<Feedback, 7> expected{Feedback::reward, Feedback::reward, Feedback::reward, Feedback::none,
                                           Feedback::none,   Feedback::reward, Feedback::reward};
    for (std::size_t i = 0; i < expected.size(); ++i) {
        EXPECT_EQ(t.strategy().name, (i >= 3 && i < 5) ? "R-/P-" : "R+/P+");
        const TrainerResponse r = t.respond(0, 0);
        EXPECT_EQ(r.feedback, expected[i]) << "response " << i;
        if (r.delay) {
            EXPECT_DOUBLE_EQ(*r.delay, 0.5);
        }
    }
    EXPECT_THROW(LoftinTrainer(right_action_policy({0}), rp, ResponseDelay::gamma(), Rng(1),
                               {StrategySwitch{3, silent}, StrategySwitch{3, rp}}),
                 std::invalid_argument);
    EXPECT_THROW(LoftinTrainer(right_action_policy({0}), FeedbackStrategy{"bad", 1.5, 0.0, 0.0},
                               ResponseDelay::gamma(), Rng(1)),
                 std::invalid_argument);
}

TEST(LoftinTrainer, SeededAndReproducible)
{
    const FeedbackStrategy k{"k", 0.4, 0.5, 0.2};
    LoftinTrainer a(right_action_policy({0, 1}), k, ResponseDelay::gamma(), Rng(99));
    LoftinTrainer b(right_action_policy({0, 1}), k, ResponseDelay::gamma(), Rng(99));
    for (int i = 0; i < 1000; ++i) {
        const TrainerResponse ra = a.respond(static_cast<StateId>(i % 2), static_cast<ActionId>(i % 3 == 0));
        const TrainerResponse rb = b.respond(static_cast<StateId>(i % 2), static_cast<ActionId>(i % 3 == 0));
        EXPECT_EQ(ra.feedback, rb.feedback);
        EXPECT_EQ(ra.delay, rb.delay);
    }
}

// Gamma(2, theta): P(X < c) = 1 - e^{-c/theta}(1 + c/theta), and
// E[X 1{X < c}] = 2 theta P(Gamma(3, theta) < c).
double gamma2_cdf(double c, double th) { return 1.0 - std::exp(-c / th) * (1.0 + c / th); }
double gamma3_cdf(double c, double th)
{
    const double x = c / th;
    return 1.0 - std::exp(-x) * (1.0 + x + 0.5 * x * x);
}

TEST(ResponseDelay, ClippedGammaMatchesItsClosedForm)
{
    const double th = 0.28, lo = 0.2, hi = 2.0;
    const ResponseDelay d = ResponseDelay::gamma();
    EXPECT_TRUE(d.is_gamma());
    Rng rng(2024);
    constexpr int n = 200000;
    int at_lo = 0;
    int at_hi = 0;
    double sum = 0.0;
    for (int i = 0; i < n; ++i) {
        const double x = d.sample(rng);
        ASSERT_GE(x, lo);
        ASSERT_LE(x, hi);
        at_lo += x == lo ? 1 : 0;
        at_hi += x == hi ? 1 : 0;
        sum += x;
    }
    const double p_lo = gamma2_cdf(lo, th);       // ~0.1608
    const double p_hi = 1.0 - gamma2_cdf(hi, th); // ~0.0064
    EXPECT_NEAR(static_cast<double>(at_lo) / n, p_lo, tol(p_lo, n));
    EXPECT_NEAR(static_cast<double>(at_hi) / n, p_hi, tol(p_hi, n));
    const double mean = lo * p_lo + 2.0 * th * (gamma3_cdf(hi, th) - gamma3_cdf(lo, th)) + hi * p_hi;
    // The clipped delay's sd is below the gamma's, sqrt(2) theta.
    EXPECT_NEAR(sum / n, mean, 5.0 * std::sqrt(2.0) * th / std::sqrt(static_cast<double>(n)));
    EXPECT_GT(mean, 0.5);
    EXPECT_LT(mean, 0.65);
}

TEST(ResponseDelay, UniformAndValidation)
{
    const ResponseDelay d = ResponseDelay::uniform(0.2, 0.8);
    Rng rng(5);
    constexpr int n = 100000;
    double sum = 0.0;
    for (int i = 0; i < n; ++i) {
        const double x = d.sample(rng);
        ASSERT_GE(x, 0.2);
        ASSERT_LE(x, 0.8);
        sum += x;
    }
    // sd of U(0.2, 0.8) = 0.6 / sqrt(12).
    EXPECT_NEAR(sum / n, 0.5, 5.0 * 0.6 / std::sqrt(12.0 * n));
    EXPECT_THROW((void)ResponseDelay::uniform(0.8, 0.2), std::invalid_argument);
    EXPECT_THROW((void)ResponseDelay::gamma(0.0), std::invalid_argument);
    EXPECT_THROW((void)ResponseDelay::gamma(2.0, 0.28, 1.0, 0.5), std::invalid_argument);
}

TEST(ActionAssignmentTrainer, SuggestionFrequencies)
{
    ActionAssignmentTrainer t(right_action_sets({{1, 2}}), 4, 0.2, 0.3, Rng(8));
    constexpr int n = 100000;
    std::array<int, 4> counts{};
    int silent = 0;
    for (int i = 0; i < n; ++i) {
        const auto a = t.suggest(0);
        if (!a) {
            ++silent;
            continue;
        }
        ASSERT_LT(*a, 4u);
        ++counts[*a];
    }
    EXPECT_NEAR(static_cast<double>(silent) / n, 0.3, tol(0.3, n));
    // Wrong 0 and 3: 0.7 * 0.2 / 2 = 0.07; right 1 and 2: 0.7 * 0.8 / 2 = 0.28.
    const std::array<double, 4> p{0.07, 0.28, 0.28, 0.07};
    for (std::size_t a = 0; a < 4; ++a) {
        EXPECT_NEAR(static_cast<double>(counts[a]) / n, p[a], tol(p[a], n)) << "action " << a;
    }
}

TEST(ActionAssignmentTrainer, EdgeCases)
{
    // Every action right: an error still suggests a right action.
    ActionAssignmentTrainer all_right(right_action_sets({{0, 1}}), 2, 1.0, 0.0, Rng(1));
    for (int i = 0; i < 100; ++i) {
        const auto a = all_right.suggest(0);
        ASSERT_TRUE(a.has_value());
        EXPECT_LT(*a, 2u);
    }
    ActionAssignmentTrainer none_right(right_action_sets({{}}), 2, 0.0, 0.0, Rng(1));
    EXPECT_THROW((void)none_right.suggest(0), std::invalid_argument);
    ActionAssignmentTrainer always(right_action_policy({1}), 3, 0.0, 0.0, Rng(1));
    const HumanInput in = always.input(0);
    EXPECT_EQ(in.feedback, Feedback::none);
    EXPECT_EQ(in.suggested_action, std::optional<ActionId>(1));
    EXPECT_THROW(ActionAssignmentTrainer(right_action_policy({1}), 0, 0.0, 0.0, Rng(1)), std::invalid_argument);
    EXPECT_THROW(ActionAssignmentTrainer(right_action_policy({1}), 3, 1.2, 0.0, Rng(1)), std::invalid_argument);
}

} // namespace
} // namespace clicker::learner::trainers
