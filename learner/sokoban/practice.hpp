#pragma once
// The practice phase's fixed sequence (Raza et al., section 7.3): "a
// sequence of 50 state-action pairs, where the actions were chosen randomly",
// shown in a cycle until the participant gives seven consecutive correct
// inputs, scored against the optimal actions of its states (SfAA) or the
// rewards of its transitions (SfRA). The paper does not say what happens at
// a terminal state; here the walk records the move into it and then
// continues from a fresh start of the paper's distribution, so every listed
// state is live and every step is scoreable.

#include "learner/core/types.hpp"
#include "learner/sokoban/world.hpp"

#include <vector>

namespace clicker::learner::sokoban {

struct PracticeStep {
    StateId state = 0;
    ActionId action = 0; // one of the four moves, uniformly at random
    StateId next_state = 0;
};

// Throws std::logic_error if the map draws no box start cell.
[[nodiscard]] std::vector<PracticeStep> practice_sequence(const World& world, Rng& rng, std::size_t length = 50);

} // namespace clicker::learner::sokoban
