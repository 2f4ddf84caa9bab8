#pragma once
// A population of simulated trainers: not one mix of fixed strategies but a
// distribution over people, each drawn once and kept for a whole
// participation (docs/SIMULATE.md, "Trainer populations"):
//  * a type (share): the trainer's P(reward | judged right) = 1 - mu+ and
//    P(punish | judged wrong) = 1 - mu- drawn from Beta distributions,
//    optionally restricted to one of Loftin et al.'s strategy classes;
//  * the trainer error epsilon (Beta, the type's or the population's);
//  * silent trainers: a share whose feedback chances are scaled down;
//  * response delay: Gamma with a per-trainer mean drawn from a range;
//  * strategy switches within a block (Loftin et al. Table II): from the
//    trainer's class to another with the row's probabilities, at a step
//    drawn from a range;
//  * speed dependence (Peng et al. Figure 6's direction): the feedback
//    chances scaled by a factor at fast steps, linearly back to 1 at slow
//    ones (default off: factor 1);
//  * action assignment (Raza et al.): an SfAA suggestion as often as the
//    trainer gives feedback, wrong with probability epsilon minus a
//    correctness gain.
// Pure and deterministic for a seed.

#include "learner/core/feedback_model.hpp"
#include "learner/trainers/loftin_trainer.hpp"
#include "learner/trainers/rate_distribution.hpp"
#include "learner/trainers/response_delay.hpp"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace clicker::learner::trainers {

// Loftin et al. 2014, section V: R+ when mu+ < 1/2 (else R-), P+ when mu- < 1/2 (else P-).
[[nodiscard]] std::string strategy_class(double mu_plus, double mu_minus);
[[nodiscard]] bool is_strategy_class(const std::string& name);

struct TrainerType {
    std::string name;
    double share = 1.0;
    RateDistribution reward{0.25, 0.0};             // P(reward | judged right) = 1 - mu+
    std::optional<RateDistribution> punish;         // P(punish | judged wrong) = 1 - mu-; empty: equal to reward
    std::optional<RateDistribution> epsilon;        // empty: the population's
    std::string strategy_class;                     // empty, or a class the draws are kept within
};

struct SilentTrainers {
    double share = 0.0;  // of all trainers
    double factor = 0.05; // their feedback chances (and suggestions) times this
};

struct SpeedDependence {
    double fast_ms = 500.0;
    double slow_ms = 2000.0;
    double fast_factor = 1.0; // at intervals <= fast_ms; 1 at >= slow_ms; linear between
    [[nodiscard]] double factor(double interval_ms) const;
};

struct StrategyDrift {
    // begin class -> (end class -> weight); a class without a row never switches.
    std::map<std::string, std::map<std::string, double>> rows;
    int after_min = 10; // the switch happens before response number [after_min, after_max]
    int after_max = 60;
};

struct DelayModel {
    bool uniform = false; // Uniform[low, high] instead of the clipped Gamma (a legacy fixed mix)
    double shape = 2.0;
    double scale = 0.28; // seconds; used when mean_min/max are not set
    double low = 0.2;    // clip, seconds
    double high = 2.0;
    std::optional<double> mean_min; // per-trainer mean delay drawn uniformly in [mean_min, mean_max]
    std::optional<double> mean_max;
};

struct ActionAssignmentModel {
    double correctness_gain = 0.0; // SfAA suggestion error = max(0, epsilon - gain)
};

// One drawn trainer.
struct TrainerProfile {
    std::string type;
    std::string strategy_class;        // of `strategy`
    FeedbackStrategy strategy;         // the trainer's own (epsilon included)
    bool silent = false;
    ResponseDelay delay = ResponseDelay::gamma();
    SpeedDependence speed;
    // The end classes a block may switch to, with their weights and the
    // strategy this trainer uses in each.
    std::vector<std::pair<std::string, double>> switch_weights;
    std::map<std::string, FeedbackStrategy> switch_strategies;
    int switch_after_min = 10;
    int switch_after_max = 60;
    std::optional<double> suggest_rate;     // SfAA, when the population models it
    std::optional<double> suggestion_error;

    // The strategy switches of one block (empty: none), drawn anew per block.
    [[nodiscard]] std::vector<StrategySwitch> block_schedule(Rng& rng) const;
};

struct TrainerPopulation {
    std::vector<TrainerType> types;
    RateDistribution epsilon{0.1, 0.0};
    SilentTrainers silent;
    DelayModel delay;
    SpeedDependence speed;
    StrategyDrift drift;
    std::optional<ActionAssignmentModel> action_assignment;

    // Throws std::invalid_argument naming the problem (no type, a share <= 0,
    // a bad rate, an unknown class, a bad range).
    void validate() const;
    [[nodiscard]] TrainerProfile draw(Rng& rng) const;
};

} // namespace clicker::learner::trainers
