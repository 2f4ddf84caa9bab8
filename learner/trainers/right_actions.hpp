#pragma once
// "Is this action right in this state?" in the forms a simulated trainer
// accepts, so one trainer works on every domain.

#include "learner/core/types.hpp"

#include <functional>
#include <vector>

namespace clicker::learner::trainers {

using RightActionTest = std::function<bool(StateId, ActionId)>;

// Right iff a is in right_actions[s]; a state outside the table throws
// std::out_of_range when asked.
[[nodiscard]] RightActionTest right_action_sets(std::vector<std::vector<ActionId>> right_actions);

// Right iff a == policy[s] (one right action per state, e.g. the chase
// target); a state outside the table throws std::out_of_range when asked.
[[nodiscard]] RightActionTest right_action_policy(std::vector<ActionId> policy);

// The right actions among 0..num_actions-1 in s, in increasing order.
[[nodiscard]] std::vector<ActionId> right_actions_in(const RightActionTest& is_right, StateId s,
                                                     std::size_t num_actions);

} // namespace clicker::learner::trainers
