#pragma once
// A training block as the study describes it (docs/STUDY_FORMAT.md,
// "Training blocks"), parsed from the phase's untrusted `block` object into
// plain values. Parsing never throws: every problem becomes a StudyError with
// the JSON path of the bad field and what was expected.

#include "learner/speed/speed_model.hpp"
#include "server/study/study_error.hpp"

#include <nlohmann/json.hpp>

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace clicker::training {

enum class Domain { cleanup, chase, sokoban };
enum class InputMode { feedback, action };
enum class LearnerKind { goal_sabl, contextual_sabl, isabl, m0, m_plus0, tamer, coach, q_sfra, q_sfaa, scripted };
enum class PolicyMode { exact, burlap_2015 };
// Where the prior over task hypotheses comes from. `given` carries explicit
// probabilities; server/language resolves `language` (the dog's command-
// language model) into `given` when the block is assigned, so sessions only
// ever see uniform or given.
enum class TaskPriorSource { uniform, given, language };
// goal_sabl's prior over feedback strategies at a block's start: the block's
// own priors every time (`reset`), or the strategy posterior the same dog
// ended its previous block with (`carry`, as the 2015 agent did across
// episodes); server/language writes the carried values into the block.
enum class StrategyPrior { reset, carry };

struct StrategySpec {
    std::string name;
    double mu_plus = 0.75;  // P(no feedback | right action)
    double mu_minus = 0.75; // P(no feedback | wrong action)
    double epsilon = 0.1;   // trainer error rate
    double prior = 0.0;
};

struct LearnerSpec {
    LearnerKind kind = LearnerKind::goal_sabl;
    PolicyMode policy = PolicyMode::exact;
    std::vector<StrategySpec> strategies; // empty: the July-2015 set (default_2015_strategies)
    TaskPriorSource task_prior = TaskPriorSource::uniform;
    std::map<std::string, double> task_prior_probabilities; // for `given`, by task name
    std::string language_dog;        // `language`: the participant's dog whose model gives the prior
    std::string language_pretrained; // `language`: a study resource the dog's model starts from (empty: fresh)
    StrategyPrior strategy_prior = StrategyPrior::reset;
    // Learning rate: Q-learning (SfRA/SfAA, Raza et al.: 0.1), TAMER and
    // COACH 0.1; M-0/M+0 0.2 (Loftin's TAMERAgent default) unless the block sets it.
    double alpha = 0.1, gamma = 0.95, epsilon = 0.0;
    std::vector<std::string> script;                          // scripted: action names, cycled
};

// "Finish training" only once the block has run this long (both, when both
// are set): a press before is recorded and refused.
struct FinishMinimum {
    int steps = 0;          // the step on screen is at least this (1-based)
    double seconds = 0.0;   // at least this much stepping time (pauses excluded)
};

struct StopRules {
    bool finish_button = false;
    FinishMinimum finish_after;
    std::optional<int> max_steps;
    std::optional<double> time_limit_s;
    bool learned = false; // the MAP task equals the target task
};

struct Keys {
    std::string reward = "p";
    std::string punish = "n";
    std::string finish; // empty: the button only
};

// A tutorial prompt (docs/STUDY_FORMAT.md, "Tutorial prompts"): shown with
// the first step whose outcome matches `when`, once the prompts named in
// `after` have ended and no other prompt is open; it stays until the
// participant does what it asks (or its time runs out) and then says
// `done_text` (or `missed_text`).
enum class PromptWhen { start, right_move, wrong_move, still, goal, any };
enum class PromptAsk { none, reward, punish, nothing, finish };

struct TutorialPrompt {
    std::string id;
    PromptWhen when = PromptWhen::any;
    std::vector<std::string> after;
    std::string text;         // the study's rich text (docs/STUDY_FORMAT.md, "Text files"), inline
    PromptAsk ask = PromptAsk::none;
    std::string done_text;    // said when the ask was met
    std::string missed_text;  // said when its time ran out
    int wait_s = 20;          // reward/punish: how long the agent waits for the press
    int steps = 3;            // none/nothing: how many steps the prompt stays
};

[[nodiscard]] const char* prompt_ask_name(PromptAsk a);

struct VerificationRule {
    // Passed when the agent reaches the target task's goal within this many
    // steps (the block's other stop rules still apply).
    int goal_within_steps = 0;
};

struct BlockSpec {
    Domain domain = Domain::cleanup;
    std::string environment;
    std::string command;     // empty: the environment's own command
    std::string target_task; // empty: the environment's true task
    LearnerSpec learner;
    learner::speed::SpeedModel speed;
    InputMode input = InputMode::feedback;
    Keys keys;
    StopRules stop;
    std::vector<TutorialPrompt> tutorial_prompts;
    std::optional<VerificationRule> verification;
    std::string chase_sprites = "dog_rat";
    int resume_grace_s = 120;
    nlohmann::json labels; // participant-facing words for the controls (study wording)
};

struct BlockParse {
    std::optional<BlockSpec> spec;
    std::vector<study::StudyError> errors; // empty when spec is set
};

// Checks the shape of one block object; `json_path` is where it sits in the
// study file (e.g. "/phases/4/block") and prefixes every error path.
[[nodiscard]] BlockParse parse_block(const nlohmann::json& block, const std::string& json_path);

// The words a block's "labels" may set: the training page's
// (web/js/training/training_phase.js, DEFAULT_LABELS; a test compares them).
[[nodiscard]] const std::set<std::string>& block_label_keys();

[[nodiscard]] const char* domain_name(Domain d);
[[nodiscard]] const char* learner_kind_name(LearnerKind k);

} // namespace clicker::training
