#pragma once
// Fits a trainer population to logged people (clicker fit-trainers): each
// trainer's steps counted by the action's label (right or wrong, e.g. the
// 2015 logs' .opt) and the credited feedback (reward, punishment, none).
//
// The model is Loftin et al.'s generative trainer with per-trainer
// parameters drawn from the population: P(reward | judged right) = 1 - mu+
// ~ Beta, P(punish | judged wrong) = 1 - mu- ~ Beta, epsilon ~ Beta, each
// independent. The three Betas maximise the marginal likelihood of all
// trainers (each trainer's parameters integrated out on a grid, Beta cell
// masses exact), by coordinate descent with Brent's method on each Beta's
// logit mean and log concentration. Integrating the trainers out is what
// keeps a trainer with three steps from counting as a trainer who never
// presses: the fit describes people, not the sample's quirks.

#include "learner/trainers/rate_distribution.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace clicker::learner::trainers {

struct TrainerCounts {
    std::string name;
    std::size_t right_reward = 0, right_punish = 0, right_silent = 0;
    std::size_t wrong_reward = 0, wrong_punish = 0, wrong_silent = 0;
    std::size_t unlabelled = 0;      // steps without a label (left out of the fit)
    std::size_t presses = 0;         // every press, several per window included
    std::size_t pressed_windows = 0; // windows with at least one press
    std::size_t episodes = 0;

    [[nodiscard]] std::size_t right() const { return right_reward + right_punish + right_silent; }
    [[nodiscard]] std::size_t wrong() const { return wrong_reward + wrong_punish + wrong_silent; }
    [[nodiscard]] std::size_t steps() const { return right() + wrong(); }
    TrainerCounts& operator+=(const TrainerCounts& o);
};

// Per-step rates over labelled steps (each in [0, 1], 0 where undefined).
struct StepRates {
    std::size_t steps = 0;
    double right_share = 0;        // P(label right)
    double feedback = 0;           // P(explicit feedback on a step)
    double reward_if_right = 0;    // P(reward | right)
    double punish_if_right = 0;    // P(punish | right)
    double reward_if_wrong = 0;    // P(reward | wrong)
    double punish_if_wrong = 0;    // P(punish | wrong)
    double error = 0;              // share of explicit feedback contradicting the label (Loftin's epsilon estimate)
};

// Pooled over every step of the trainers (the logs' per-step rates).
[[nodiscard]] StepRates pooled_rates(const std::vector<TrainerCounts>& trainers);

struct TrainerEstimate {
    std::string name;
    std::size_t steps = 0;
    double reward = 0, punish = 0, epsilon = 0; // posterior means under the fitted population
    std::string strategy_class;                 // of the posterior means (Loftin's 0.5 rule)
};

struct FitOptions {
    std::size_t grid = 40;         // cells for each feedback chance on [0, 1]
    std::size_t epsilon_grid = 20; // cells for epsilon on [0, 1]
    int max_sweeps = 60;
    double tolerance = 1e-7;       // stop when a sweep gains less log-likelihood than this
};

struct PopulationFit {
    RateDistribution reward;  // P(reward | judged right) across trainers
    RateDistribution punish;  // P(punish | judged wrong)
    RateDistribution epsilon;
    double log_likelihood = 0; // of every trainer's counts, parameters integrated out
    int sweeps = 0;
    std::vector<TrainerEstimate> trainers;
};

// Throws std::invalid_argument when no trainer has a labelled step.
[[nodiscard]] PopulationFit fit_population(const std::vector<TrainerCounts>& trainers, const FitOptions& options = {});

// The marginal log-likelihood of `trainers` under given distributions (the
// held-out check: a population fitted on other people, scored on these).
[[nodiscard]] double population_log_likelihood(const std::vector<TrainerCounts>& trainers, const RateDistribution& reward,
                                               const RateDistribution& punish, const RateDistribution& epsilon,
                                               const FitOptions& options = {});

// The per-step rates a trainer of the population shows on average, where a
// share `right_share` of the actions is right (the expectation over the
// population; independent draws).
[[nodiscard]] StepRates expected_rates(const RateDistribution& reward, const RateDistribution& punish,
                                       const RateDistribution& epsilon, double right_share);

} // namespace clicker::learner::trainers
