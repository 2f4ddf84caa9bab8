#pragma once
// Whether a participant's input was correct, by the paper's oracle (Raza et
// al., section 8): "An ideal user (oracle) would always assign optimal
// actions in case of action assignment. Moreover, in case of reward
// assignment, he/she would always assign positive rewards for optimal actions
// and negative rewards for non-optimal actions." Optimal is
// World::optimal_actions. The paper discarded the exit steps of terminal
// states before scoring; callers should do the same.

#include "learner/core/types.hpp"
#include "learner/sokoban/world.hpp"

namespace clicker::learner::sokoban {

// SfRA: a reward for an optimal action or a punishment for any other is
// correct. Throws std::invalid_argument for Feedback::none (nothing to score).
[[nodiscard]] bool feedback_correct(const World& world, StateId s, ActionId taken, Feedback f);

// SfAA: the suggested action is correct iff it is optimal in s.
[[nodiscard]] bool suggestion_correct(const World& world, StateId s, ActionId suggested);

} // namespace clicker::learner::sokoban
