#pragma once
// A simulated trainer for action assignment (Raza et al.): before the agent
// acts, it suggests an action. It stays silent with probability silence,
// otherwise suggests a wrong action with probability error_rate (a right one
// if the state has no wrong action) and a right action otherwise, uniformly
// within the chosen group.

#include "learner/core/types.hpp"
#include "learner/trainers/right_actions.hpp"

#include <optional>

namespace clicker::learner::trainers {

class ActionAssignmentTrainer {
public:
    // Throws std::invalid_argument for an empty test, num_actions == 0, or
    // rates outside [0, 1].
    ActionAssignmentTrainer(RightActionTest is_right, std::size_t num_actions, double error_rate, double silence,
                            Rng rng);

    // The suggestion for s, or nothing. Throws std::invalid_argument if a
    // right action is to be suggested but s has none.
    std::optional<ActionId> suggest(StateId s);

    // The suggestion packed as the learner sees it.
    HumanInput input(StateId s) { return HumanInput{Feedback::none, suggest(s)}; }

private:
    RightActionTest is_right_;
    std::size_t num_actions_;
    double error_rate_;
    double silence_;
    Rng rng_;
};

} // namespace clicker::learner::trainers
