#pragma once
// Replays the July-2015 goal-directed SABL study logs (one session folder at
// a time) and produces the belief blocks the agent would have logged, under
// the rule of shared/fixtures/lambdas-2015/README.md:
//  * a fresh episode (another command, or another start state) starts from
//    the product of its logged block-0 marginals (the task prior came from
//    the command-language model, which is not replayed here), with a new
//    Burlap2015TaskPolicy per task, planned from the start state;
//  * a repeated command from the same start state (the 2015 key: agent and
//    block cells, no direction) keeps the joint P(task, strategy) and the
//    task policies with their plan caches; if the logged strategy set lost a
//    strategy there (R+/P- dropped), the joint is rebuilt as the previous task
//    posterior times the renormalised remaining strategies;
//  * step i updates with (s_i, a_i, r_i) of the same record.

#include "learner/language/language_model.hpp"
#include "learner/replay/belief_log.hpp"
#include "learner/replay/episode_log.hpp"

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace clicker::learner::replay {

struct LoggedEpisode {
    std::string command;
    EpisodeLog episode;
    BeliefLog task_beliefs;     // block 0 is the task prior used by the replay
    BeliefLog strategy_beliefs; // block 0 is the strategy prior of a fresh episode
};

struct EpisodeReplay {
    BeliefLog task_beliefs;     // block 0 + one block per step, as the agent would log them
    BeliefLog strategy_beliefs;
    bool carried_over = false;     // joint and policies kept from the previous episode
    bool dropped_strategy = false; // a strategy was removed at the start of this episode
    // Against the logged blocks (infinity when names or block counts differ).
    double max_task_deviation = 0.0;
    double max_strategy_deviation = 0.0;
    // The first block (0 = prior, i + 1 = after step i) off by more than the tolerance.
    std::optional<std::size_t> first_bad_block;
    bool reproduced = false;
    // Diagnostics: the logged action equals pi_{t*}(s_i) for the most likely task t*.
    std::size_t steps = 0;
    std::size_t agent_action_matches = 0;
    std::vector<std::size_t> agent_action_mismatches; // the steps where it does not
    // The steps whose logged next state differs from the simulator's successor.
    std::vector<std::size_t> transition_mismatches;
    // How far logged block 0 of the strategies is from what the chain rule
    // predicts (first episode 0.32/0.36/0.32, else the previous posterior,
    // renormalised after a drop, the saved distribution after a restore).
    double strategy_prior_chain_deviation = 0.0;
    // With PriorSource::language: block 0 of a fresh episode is the language
    // model's prior (prior_predicted), and how far it is from the logged one.
    bool prior_predicted = false;
    double prior_max_deviation = 0.0;      // max over tasks |predicted - logged|
    double prior_mean_abs_deviation = 0.0; // mean over tasks |predicted - logged|
};

// Where a fresh episode's task prior comes from: the log's block 0, or our
// command-language model trained along the session as the 2015 agent was
// (a fresh model per session folder; it learns once per run of a repeated
// command, at the end of the run, from the run's final task posterior as
// replayed here, with the run's start state).
enum class PriorSource { log, language };

// The replay rule, with switches for the misreadings the README rules out
// (each breaks reproduction somewhere in the study logs).
struct ReplayOptions {
    double tolerance = 1e-9;           // per-entry bound for "reproduced"
    bool keep_policies = true;         // a repeated command keeps its task policies and plan caches
    bool keep_joint = true;            // a repeated command keeps the joint (else: product of logged block 0)
    PriorSource priors = PriorSource::log;
    bool learn_once_per_run = true;    // language priors: learn at the end of a run (else after every episode)
    language::LanguageModelOptions language; // used with PriorSource::language
};

// Replays the episodes of one session in order. Throws std::invalid_argument
// for logs that do not fit together (unknown action or strategy names, a
// state that the recorded dynamics cannot reach, names that change within a
// repeated command).
[[nodiscard]] std::vector<EpisodeReplay> replay_session(const std::vector<LoggedEpisode>& episodes,
                                                        const ReplayOptions& options = {});

// Reads episodeNNN.episode, commandsNNN.commands, beliefsNNN.tbeliefs and
// beliefsNNN.sbeliefs for NNN = 000, 001, ... up to the first missing
// episode file. Throws std::invalid_argument if the folder has no episode
// or a file of an existing episode is missing or unreadable.
[[nodiscard]] std::vector<LoggedEpisode> read_session(const std::filesystem::path& dir);

// Writes out_dir/beliefsNNN.tbeliefs and .sbeliefs for every replayed
// episode, in the logged text layout (creating out_dir). Throws
// std::runtime_error if a file cannot be written.
void write_replay(const std::filesystem::path& out_dir, const std::vector<EpisodeReplay>& replays);

// "beliefs007" for 7: the logs' file stem.
[[nodiscard]] std::string belief_file_stem(std::size_t episode);

} // namespace clicker::learner::replay
