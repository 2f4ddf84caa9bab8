#pragma once
// Exact shortest solutions of a deterministic puzzle with four moves per
// state: a breadth-first search backwards from the goal states over the
// whole (small) state space. Sokoban uses it for both its deadlock test
// (no goal state is reachable) and its optimal actions.

#include "learner/core/types.hpp"

#include <array>
#include <vector>

namespace clicker::learner::sokoban {

inline constexpr int unreachable = -1;

// next[s][m] is the state that move m leads to from s; goal[s] marks the
// states where the puzzle is solved (moves out of them are not followed).
// Returns, for each state, the fewest moves to a goal state (0 in a goal
// state), or `unreachable`. Throws std::invalid_argument if the sizes differ
// or a successor is out of range.
[[nodiscard]] std::vector<int> moves_to_goal(const std::vector<std::array<StateId, 4>>& next,
                                             const std::vector<bool>& goal);

} // namespace clicker::learner::sokoban
