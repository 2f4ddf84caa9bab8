#pragma once
// What `clicker simulate` runs and how its simulated participants behave
// (docs/SIMULATE.md). Defaults follow Loftin et al.'s generative trainer and
// the response-time fit in /work/shared/research/learner-algorithms.md; every
// field can be changed from a JSON file (--trainers FILE) without rebuilding.

#include "learner/core/feedback_model.hpp"
#include "learner/trainers/trainer_population.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace clicker::simulate {

// One trainer type of the mix: Loftin's (epsilon, mu+, mu-) and its share.
struct StrategyShare {
    learner::FeedbackStrategy strategy;
    double weight = 1.0;
};

struct DelayConfig {
    std::string distribution = "gamma"; // "gamma" (shape, scale) or "uniform" (low, high)
    double shape = 2.0;                 // gamma k
    double scale = 0.28;                // gamma theta, seconds (mean k * theta = 0.56 s)
    double low = 0.2;                   // clip (gamma) or range (uniform), seconds
    double high = 2.0;
};

// Raza et al.'s action-assignment study (Sokoban): the SfAA trainer and the
// practice phases. SfRA blocks use the participant's Loftin strategy.
struct ActionAssignmentConfig {
    double error_rate = 0.1;          // SfAA: a suggestion is a random non-optimal move
    double suggest_rate = 0.8;        // SfAA: suggests at all while a step is on screen
    double practice_error_rate = 0.1; // practice_feedback: an answer is wrong
    double input_seconds_min = 0.5;   // practice: time before each move or answer
    double input_seconds_max = 2.0;
};

struct TrainerConfig {
    // A fixed mix: each participant draws one strategy (by weight) and keeps
    // it; the delay is everyone's. Used when `population` is not set.
    std::vector<StrategyShare> strategies;
    DelayConfig delay;
    // A distribution over trainers (a study's simulation.json), drawn once per participant.
    std::optional<learner::trainers::TrainerPopulation> population;
    // The paper's numbers the population is meant to reproduce
    // (simulation.json "compare", read by simulate --compare-paper).
    nlohmann::json compare = nlohmann::json::array();
    double screening_pass = 0.97;      // sees the colour plates correctly
    double verification_pass = 0.9;    // understood the tutorial (else judges every action the wrong way round)
    double decline_consent = 0.0;      // declines the consent
    double key_presses = 0.5;          // share of presses made with the keys (the rest: buttons)
    // "Finish training": once the agent has reached the target task's goal
    // and stayed this many further steps, or after `patience_steps` steps.
    int finish_after_goal_steps = 1;
    int patience_steps = 150;
    // Chase: "Finish training" once the agent's last this-many actions were
    // all right (in the participant's eyes), or after `patience_steps`.
    int finish_after_correct_steps = 10;
    ActionAssignmentConfig action_assignment;
    double page_seconds_min = 3.0;     // time spent on each non-training page
    double page_seconds_max = 25.0;
    double arrival_seconds = 2.0;      // mean gap between two participants' arrivals
};

struct SimulationConfig {
    std::filesystem::path study_dir;
    std::filesystem::path db_file;
    int participants = 100;
    std::uint64_t seed = 1;
    TrainerConfig trainers;
};

// The defaults: the July-2015 strategy set as the mix, with its priors as
// the shares (balanced 0.32, R+/P- 0.36, R-/P+ 0.32).
[[nodiscard]] TrainerConfig default_trainers();

// Overrides fields of `base` from a JSON object (the keys of docs/SIMULATE.md).
// Returns an error sentence naming the bad field, or empty.
[[nodiscard]] std::string apply_trainer_json(const nlohmann::json& j, TrainerConfig& base);

// The population the participants are drawn from: `population`, or the
// fixed mix of `strategies` with everyone's `delay`.
[[nodiscard]] learner::trainers::TrainerPopulation effective_population(const TrainerConfig& t);

// The study's own trainers: STUDY_DIR/simulation.json applied over `base`
// when the file exists (`found` says whether it did). Returns an error
// sentence (unreadable, not JSON, a bad field), or empty.
[[nodiscard]] std::string apply_study_trainers(const std::filesystem::path& study_dir, TrainerConfig& base, bool& found);

// Reads a JSON file and applies it (--trainers FILE); an error sentence or empty.
[[nodiscard]] std::string apply_trainer_file(const std::filesystem::path& file, TrainerConfig& base);

} // namespace clicker::simulate
