#pragma once
// What a simulated human needs to know about a training block's domain to
// judge it: the state the page shows (the protocol's `state` JSON), the
// action a `step` names, and whether that action is right for the block's
// target. SimulatedPage speaks only to this interface, so one page serves
// every domain (CleanupJudge, ChaseJudge, SokobanJudge). Judges are
// read-only once built and shared by every page of their block kind.

#include "learner/core/types.hpp"

#include <nlohmann/json.hpp>

#include <optional>
#include <cstddef>
#include <string>

namespace clicker::simulate {

// One step as the participant saw it, for the finish rule.
struct JudgedStep {
    std::optional<learner::StateId> before; // the state the action was taken in
    std::optional<learner::ActionId> action;
    std::optional<learner::StateId> after;  // the state now on screen
    bool seen_right = false;                // the participant's own reading (a misunderstanding included)
};

class BlockJudge {
public:
    virtual ~BlockJudge() = default;

    // The state the page draws (welcome's or a step's `state`), or nullopt
    // if it is not a state of this block.
    [[nodiscard]] virtual std::optional<learner::StateId> shown_state(const nlohmann::json& state) const = 0;

    // The state a `step` message's action answered. By default the state
    // shown before it; a domain whose step names it (chase: `observed`) overrides.
    [[nodiscard]] virtual std::optional<learner::StateId> acted_in(const nlohmann::json& step,
                                                                   std::optional<learner::StateId> shown_before) const
    {
        (void)step;
        return shown_before;
    }

    // The action a `step` names, or nullopt for a name of another domain.
    [[nodiscard]] virtual std::optional<learner::ActionId> action_of(const std::string& name) const = 0;
    [[nodiscard]] virtual std::string action_name(learner::ActionId a) const = 0;

    // Whether a is right in s for the block's target, or nullopt where the
    // server does not score it either (Sokoban's exit from a terminal state):
    // the participant then gives nothing.
    [[nodiscard]] virtual std::optional<bool> judge(learner::StateId s, learner::ActionId a) const = 0;

    // Action input: the actions 0..n-1 are the ones a participant may
    // suggest (0: the domain takes no suggestions), and whether any may be
    // suggested while s is on screen (not in a terminal Sokoban state, whose
    // only action is exit).
    [[nodiscard]] virtual std::size_t suggestible_actions() const { return 0; }
    [[nodiscard]] virtual bool can_suggest_in(learner::StateId s) const
    {
        (void)s;
        return false;
    }

    // The finish rule's count after one more step (docs/SIMULATE.md,
    // "Stopping"); the page presses "Finish training" once it reaches the
    // participant's threshold. Cleanup: steps seen at the target's goal;
    // chase: consecutive actions seen right.
    [[nodiscard]] virtual int progress(int so_far, const JudgedStep& step) const = 0;
};

} // namespace clicker::simulate
