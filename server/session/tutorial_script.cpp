#include "server/session/tutorial_script.hpp"

#include <algorithm>

namespace clicker::session {

using training::PromptAsk;
using training::PromptWhen;
using training::TutorialPrompt;

const char* prompt_outcome_name(PromptOutcome o)
{
    switch (o) {
    case PromptOutcome::done: return "done";
    case PromptOutcome::missed: return "missed";
    case PromptOutcome::shown: return "shown";
    }
    return "shown";
}

TutorialScript::TutorialScript(const std::vector<TutorialPrompt>& prompts) : prompts_(prompts) {}

bool TutorialScript::matches(const TutorialPrompt& p, const StepFacts& f) const
{
    switch (p.when) {
    case PromptWhen::start: return f.index == 0;
    case PromptWhen::right_move: return f.moved && f.optimal.value_or(false);
    case PromptWhen::wrong_move: return f.moved && f.optimal.has_value() && !*f.optimal;
    case PromptWhen::still: return !f.moved && !f.at_goal; // waiting where the target is not
    case PromptWhen::goal: return f.at_goal;
    case PromptWhen::any: return true;
    }
    return false;
}

const TutorialPrompt* TutorialScript::step_taken(const StepFacts& facts)
{
    if (open_) {
        return nullptr;
    }
    for (const auto& p : prompts_) {
        const bool ready = std::all_of(p.after.begin(), p.after.end(), [&](const std::string& id) { return ended_.contains(id); });
        if (!started_.contains(p.id) && ready && matches(p, facts)) {
            started_.insert(p.id);
            open_ = &p;
            opened_at_ = facts.index;
            silent_ = true;
            return open_;
        }
    }
    return nullptr;
}

bool TutorialScript::holds(std::int64_t step) const
{
    return open_ && opened_at_ == step && (open_->ask == PromptAsk::reward || open_->ask == PromptAsk::punish);
}

std::optional<PromptEnd> TutorialScript::press(std::int64_t step, int value)
{
    if (!open_ || step != opened_at_) {
        return std::nullopt;
    }
    const int asked = open_->ask == PromptAsk::reward ? 1 : open_->ask == PromptAsk::punish ? -1 : 0;
    if (asked != 0 && value == asked) {
        return end(step, PromptOutcome::done);
    }
    return std::nullopt;
}

std::optional<PromptEnd> TutorialScript::window_closed(std::int64_t step, int credited)
{
    if (!open_) {
        return std::nullopt;
    }
    const bool last = step - opened_at_ + 1 >= open_->steps;
    switch (open_->ask) {
    case PromptAsk::reward:
    case PromptAsk::punish:
        // Live, the asked press ended it already: the window closed without
        // it. (A rebuild, which has no presses, reads the credited value.)
        return end(step, credited == (open_->ask == PromptAsk::reward ? 1 : -1) ? PromptOutcome::done
                                                                                : PromptOutcome::missed);
    case PromptAsk::nothing:
        // Counted from the credited values, so a rebuild counts the same.
        silent_ = silent_ && credited == 0;
        return last ? end(step, silent_ ? PromptOutcome::done : PromptOutcome::missed) : std::nullopt;
    case PromptAsk::none: return last ? end(step, PromptOutcome::shown) : std::nullopt;
    case PromptAsk::finish: return std::nullopt;
    }
    return std::nullopt;
}

std::optional<PromptEnd> TutorialScript::finished(std::int64_t step)
{
    if (!open_ || open_->ask != PromptAsk::finish) {
        return std::nullopt;
    }
    return end(step, PromptOutcome::done);
}

std::optional<PromptEnd> TutorialScript::end(std::int64_t step, PromptOutcome outcome)
{
    PromptEnd e{open_, step, outcome};
    ended_.insert(open_->id);
    open_ = nullptr;
    last_end_ = e;
    return e;
}

} // namespace clicker::session
