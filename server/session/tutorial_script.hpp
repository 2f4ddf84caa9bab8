#pragma once
// A tutorial block's prompts, driven by what the agent actually did
// (docs/STUDY_FORMAT.md, "Tutorial prompts"). At each step the first prompt
// in the study's order whose `when` matches the step (its state before and
// after, against the block's target task), whose `after` prompts have
// ended, and that has not been shown yet, starts, unless another prompt is
// still open. A prompt that asks for Reward or Punish holds its step's
// window open until that press (done) or `wait_s` (missed); one that asks
// for nothing stays `steps` steps (done when no press came); one that asks
// for Finish stays until the block ends; a plain one stays `steps` steps.
//
// Pure and deterministic: the session feeds it the steps and presses, and a
// rebuilt session replays the stored steps through it (with each step's
// credited value in place of its presses), so it says the same again.

#include "server/training/block_spec.hpp"

#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace clicker::session {

// What a prompt reacts to, about one step.
struct StepFacts {
    std::int64_t index = 0;
    bool moved = false;          // the world's state changed
    std::optional<bool> optimal; // the action was optimal for the target task (nullopt: unknown)
    bool at_goal = false;        // the target task's goal holds after the step
};

enum class PromptOutcome { done, missed, shown };
[[nodiscard]] const char* prompt_outcome_name(PromptOutcome o);

struct PromptEnd {
    const training::TutorialPrompt* prompt = nullptr;
    std::int64_t step = 0; // the step whose window it ended in
    PromptOutcome outcome = PromptOutcome::shown;
};

class TutorialScript {
public:
    explicit TutorialScript(const std::vector<training::TutorialPrompt>& prompts);

    // The step was taken: the prompt that starts with it, if any.
    const training::TutorialPrompt* step_taken(const StepFacts& facts);
    // A press of `value` (1 reward, -1 punish) in the window of `step`: the
    // prompt it answers, which ends as done.
    std::optional<PromptEnd> press(std::int64_t step, int value);
    // The window of `step` closed with its credited value: the prompt that
    // ends with it.
    std::optional<PromptEnd> window_closed(std::int64_t step, int credited);
    // The participant finished the block.
    std::optional<PromptEnd> finished(std::int64_t step);

    // The open prompt (nullptr: none).
    [[nodiscard]] const training::TutorialPrompt* open() const { return open_; }
    // Whether the window of `step` waits for the open prompt's press.
    [[nodiscard]] bool holds(std::int64_t step) const;
    // The last prompt that ended, for a page that reconnects.
    [[nodiscard]] const std::optional<PromptEnd>& last_end() const { return last_end_; }

private:
    std::optional<PromptEnd> end(std::int64_t step, PromptOutcome outcome);
    [[nodiscard]] bool matches(const training::TutorialPrompt& p, const StepFacts& f) const;

    const std::vector<training::TutorialPrompt>& prompts_;
    std::set<std::string> started_;
    std::set<std::string> ended_;
    const training::TutorialPrompt* open_ = nullptr;
    std::int64_t opened_at_ = 0;
    bool silent_ = true; // no press credited during the open prompt (for "nothing")
    std::optional<PromptEnd> last_end_;
};

} // namespace clicker::session
