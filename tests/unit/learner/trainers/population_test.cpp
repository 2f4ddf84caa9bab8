// Trainer populations (learner/trainers/trainer_population.hpp) and their
// fit to logged people (population_fit.hpp): draws follow the stated
// distributions, the fit recovers a population it was generated from, and
// the 2015 log reader counts a fixture session as counted by hand.
#include "learner/replay/feedback_counts.hpp"
#include "learner/trainers/loftin_trainer.hpp"
#include "learner/trainers/population_fit.hpp"
#include "learner/trainers/trainer_population.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>
#include <stdexcept>

namespace clicker::learner::trainers {
namespace {

TEST(RateDistribution, MeanAndSdRoundTripThroughBeta)
{
    const RateDistribution d{0.3, 0.15};
    const auto back = RateDistribution::from_beta(d.alpha(), d.beta());
    EXPECT_NEAR(back.mean, 0.3, 1e-12);
    EXPECT_NEAR(back.sd, 0.15, 1e-12);
    // Beta(2, 6): mean 0.25, variance 12 / (64 * 9).
    const auto b = RateDistribution::from_beta(2.0, 6.0);
    EXPECT_DOUBLE_EQ(b.mean, 0.25);
    EXPECT_NEAR(b.sd, std::sqrt(12.0 / 576.0), 1e-12);
    Rng rng(3);
    double sum = 0, sq = 0;
    const int n = 20000;
    for (int i = 0; i < n; ++i) {
        const double x = d.sample(rng);
        sum += x;
        sq += x * x;
    }
    EXPECT_NEAR(sum / n, 0.3, 0.01);
    EXPECT_NEAR(std::sqrt(sq / n - (sum / n) * (sum / n)), 0.15, 0.01);
    EXPECT_DOUBLE_EQ(RateDistribution::fixed(0.4).sample(rng), 0.4);
    EXPECT_THROW((RateDistribution{0.1, 0.31}).validate(), std::invalid_argument); // 0.31^2 > 0.09
    EXPECT_THROW((RateDistribution{1.2, 0.0}).validate(), std::invalid_argument);
}

TEST(TrainerPopulation, TypesKeepTheirSharesAndClasses)
{
    TrainerPopulation pop;
    pop.types = {{"R+/P+", 0.41, {0.8, 0.1}, RateDistribution{0.8, 0.1}, std::nullopt, "R+/P+"},
                 {"R+/P-", 0.55, {0.8, 0.1}, RateDistribution{0.1, 0.08}, std::nullopt, "R+/P-"},
                 {"R-/P+", 0.04, {0.45, 0.2}, RateDistribution{0.8, 0.1}, std::nullopt, "R-/P+"}};
    pop.epsilon = {0.085, 0.05};
    pop.validate();
    Rng rng(7);
    std::map<std::string, int> classes;
    double eps = 0;
    const int n = 20000;
    for (int i = 0; i < n; ++i) {
        const TrainerProfile p = pop.draw(rng);
        EXPECT_EQ(p.strategy_class, p.type); // drawn within the type's class
        ++classes[p.strategy_class];
        eps += p.strategy.epsilon;
    }
    EXPECT_NEAR(classes["R+/P+"] / double(n), 0.41, 0.015);
    EXPECT_NEAR(classes["R+/P-"] / double(n), 0.55, 0.015);
    EXPECT_NEAR(classes["R-/P+"] / double(n), 0.04, 0.005);
    EXPECT_NEAR(eps / n, 0.085, 0.003);
}

TEST(TrainerPopulation, SilentTrainersDelaysAndSuggestions)
{
    TrainerPopulation pop;
    pop.types = {{"raza", 1.0, RateDistribution::fixed(0.8), std::nullopt, RateDistribution::fixed(0.2), ""}};
    pop.silent = {0.25, 0.05};
    pop.delay.mean_min = 0.54;
    pop.delay.mean_max = 1.09;
    pop.action_assignment = ActionAssignmentModel{0.07};
    Rng rng(11);
    int silent = 0;
    for (int i = 0; i < 4000; ++i) {
        const TrainerProfile p = pop.draw(rng);
        const double chance = p.silent ? 0.8 * 0.05 : 0.8;
        EXPECT_NEAR(p.strategy.mu_plus, 1.0 - chance, 1e-12);
        EXPECT_NEAR(p.strategy.mu_minus, 1.0 - chance, 1e-12); // punish = reward for this type
        EXPECT_NEAR(*p.suggest_rate, chance, 1e-12);
        EXPECT_NEAR(*p.suggestion_error, 0.13, 1e-12);    // epsilon 0.2 minus the 0.07 gain
        silent += p.silent ? 1 : 0;
    }
    EXPECT_NEAR(silent / 4000.0, 0.25, 0.03);
    // A per-trainer mean delay in Hockley's range: Gamma(2, mean / 2), clipped to [0.2, 2] s.
    double sum = 0;
    Rng r2(5);
    const TrainerProfile one = pop.draw(r2);
    for (int i = 0; i < 20000; ++i) {
        sum += one.delay.sample(r2);
    }
    EXPECT_GT(sum / 20000, 0.5);
    EXPECT_LT(sum / 20000, 1.1);
}

TEST(TrainerPopulation, SpeedDependenceIsLinearBetweenFastAndSlow)
{
    SpeedDependence s{500.0, 2000.0, 0.5};
    EXPECT_DOUBLE_EQ(s.factor(400.0), 0.5);
    EXPECT_DOUBLE_EQ(s.factor(500.0), 0.5);
    EXPECT_DOUBLE_EQ(s.factor(1250.0), 0.75);
    EXPECT_DOUBLE_EQ(s.factor(2000.0), 1.0);
    EXPECT_DOUBLE_EQ(SpeedDependence{}.factor(500.0), 1.0); // off by default
    // The trainer presses at all with probability (1 - mu) * factor.
    LoftinTrainer t([](StateId, ActionId) { return true; }, FeedbackStrategy{"k", 0.0, 0.0, 0.0}, ResponseDelay::uniform(0.3, 0.3),
                    Rng(1));
    int presses = 0;
    for (int i = 0; i < 10000; ++i) {
        presses += t.respond(0, 0, s.factor(1250.0)).feedback == Feedback::reward ? 1 : 0;
    }
    EXPECT_NEAR(presses / 10000.0, 0.75, 0.02);
}

TEST(TrainerPopulation, SwitchesFollowTheRowOfTheTrainersClass)
{
    TrainerPopulation pop;
    pop.types = {{"R+/P-", 1.0, RateDistribution::fixed(0.8), RateDistribution::fixed(0.1), RateDistribution::fixed(0.0), "R+/P-"},
                 {"R+/P+", 1e-9, RateDistribution::fixed(0.9), RateDistribution::fixed(0.7), RateDistribution::fixed(0.0), "R+/P+"}};
    // Loftin et al. Table II's R+/P- row: 10 to R+/P+, 52 stay, 1 to R-/P+, 1 to R-/P-.
    pop.drift.rows["R+/P-"] = {{"R+/P+", 10}, {"R+/P-", 52}, {"R-/P+", 1}, {"R-/P-", 1}};
    pop.drift.after_min = 20;
    pop.drift.after_max = 40;
    Rng rng(2);
    const TrainerProfile p = pop.draw(rng);
    ASSERT_EQ(p.strategy_class, "R+/P-");
    // The R+/P+ strategy comes from the R+/P+ type; R-/P+ mirrors the trainer's own chances.
    EXPECT_DOUBLE_EQ(p.switch_strategies.at("R+/P+").mu_minus, 0.3);
    EXPECT_NEAR(p.switch_strategies.at("R-/P+").mu_plus, 0.8, 1e-12);
    EXPECT_NEAR(p.switch_strategies.at("R-/P+").mu_minus, 0.1, 1e-12);
    std::map<std::string, int> ends;
    const int n = 20000;
    for (int i = 0; i < n; ++i) {
        const auto schedule = p.block_schedule(rng);
        if (schedule.empty()) {
            ++ends["R+/P-"];
            continue;
        }
        ASSERT_EQ(schedule.size(), 1u);
        EXPECT_GE(schedule[0].step, 20u);
        EXPECT_LE(schedule[0].step, 40u);
        ++ends[schedule[0].strategy.name];
    }
    EXPECT_NEAR(ends["R+/P+"] / double(n), 10.0 / 64, 0.01);
    EXPECT_NEAR(ends["R+/P-"] / double(n), 52.0 / 64, 0.01);
}

TEST(PopulationFit, ExpectedRatesByHand)
{
    // reward 0.4, punish 0.6, epsilon 0.1, half the actions right.
    const auto r = expected_rates(RateDistribution::fixed(0.4), RateDistribution::fixed(0.6), RateDistribution::fixed(0.1), 0.5);
    EXPECT_DOUBLE_EQ(r.reward_if_right, 0.36);
    EXPECT_DOUBLE_EQ(r.punish_if_right, 0.06);
    EXPECT_DOUBLE_EQ(r.reward_if_wrong, 0.04);
    EXPECT_DOUBLE_EQ(r.punish_if_wrong, 0.54);
    EXPECT_DOUBLE_EQ(r.feedback, 0.5);
    EXPECT_NEAR(r.error, 0.1, 1e-12);
}

// Trainers drawn from known Betas, each observed for 80 steps; the fit
// finds the Betas again (means within 0.05, spreads within 0.06).
TEST(PopulationFit, RecoversThePopulationItWasGeneratedFrom)
{
    const RateDistribution reward{0.3, 0.15}, punish{0.5, 0.2}, epsilon{0.1, 0.05};
    Rng rng(19);
    std::vector<TrainerCounts> trainers;
    for (int i = 0; i < 150; ++i) {
        const double r = reward.sample(rng), p = punish.sample(rng), e = epsilon.sample(rng);
        TrainerCounts c;
        c.name = "t" + std::to_string(i);
        std::uniform_real_distribution<double> u(0, 1);
        for (int s = 0; s < 80; ++s) {
            const bool right = u(rng) < 0.5;
            const bool judged_right = (u(rng) < e) != right;
            const bool press = u(rng) < (judged_right ? r : p);
            const int f = !press ? 0 : judged_right ? 1 : -1;
            ++(right ? (f > 0 ? c.right_reward : f < 0 ? c.right_punish : c.right_silent)
                     : (f > 0 ? c.wrong_reward : f < 0 ? c.wrong_punish : c.wrong_silent));
        }
        trainers.push_back(c);
    }
    FitOptions o;
    o.grid = 25;
    o.epsilon_grid = 12;
    const PopulationFit fit = fit_population(trainers, o);
    EXPECT_NEAR(fit.reward.mean, 0.3, 0.05);
    EXPECT_NEAR(fit.punish.mean, 0.5, 0.05);
    EXPECT_NEAR(fit.epsilon.mean, 0.1, 0.05);
    EXPECT_NEAR(fit.reward.sd, 0.15, 0.06);
    EXPECT_NEAR(fit.punish.sd, 0.2, 0.06);
    ASSERT_EQ(fit.trainers.size(), 150u);
    // The fitted population explains new trainers from the same source better than one fixed trainer does.
    EXPECT_GT(fit.log_likelihood, population_log_likelihood(trainers, RateDistribution::fixed(0.3),
                                                            RateDistribution::fixed(0.5), RateDistribution::fixed(0.1), o));
    EXPECT_THROW((void)fit_population({TrainerCounts{}}, o), std::invalid_argument);
}

// 1554991bfad61e_1 (five episodes), counted by hand from its files: 65 steps
// labelled right (6 rewarded, 1 punished), 22 wrong (6 punished), 13 presses.
TEST(FeedbackCounts, CountsAFixtureSessionAsByHand)
{
    const auto c = replay::read_feedback_counts(std::filesystem::path(CLICKER_FIXTURES_DIR) / "lambdas-2015" / "sessions" /
                                                "1554991bfad61e_1");
    EXPECT_EQ(c.episodes, 5u);
    EXPECT_EQ(c.right_reward, 6u);
    EXPECT_EQ(c.right_punish, 1u);
    EXPECT_EQ(c.right_silent, 58u);
    EXPECT_EQ(c.wrong_reward, 0u);
    EXPECT_EQ(c.wrong_punish, 6u);
    EXPECT_EQ(c.wrong_silent, 16u);
    EXPECT_EQ(c.presses, 13u);
    EXPECT_EQ(c.pressed_windows, 13u);
    EXPECT_EQ(c.unlabelled, 0u);
    EXPECT_THROW((void)replay::read_feedback_counts(std::filesystem::path(CLICKER_FIXTURES_DIR) / "nonexistent"),
                 std::invalid_argument);
}

} // namespace
} // namespace clicker::learner::trainers
