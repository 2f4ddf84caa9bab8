#pragma once
// The study's maze, designed from Raza et al.'s description (shared/seeds/002):
// "only one level", "only one box", "23 free spaces", "the bottom-right
// corner is the goal state" (section 6); the box starts "in one out of nine
// free spaces (middle three spaces in each row and in each column)" and the
// agent "in one of remaining twenty-two spaces" (section 7.4). The figure is
// not in the text we have, so the wall placement was chosen among all 5x5
// rooms with two walls off the middle 3x3: it is one of the three (up to
// mirroring) that give exactly the paper's 242 non-terminal states of 506
// (section 8), and the closest of them to its hand-labelled tie counts (104
// states with two optimal actions and 3 with three; here 108 and 6). Pushing
// the box south onto the bottom row is a deadlock, the trap of Figure 3.

#include "learner/sokoban/layout.hpp"

#include <string_view>

namespace clicker::learner::sokoban {

// ASCII in the parse_layout legend.
[[nodiscard]] std::string_view raza_layout_ascii();

[[nodiscard]] Layout raza_layout();

} // namespace clicker::learner::sokoban
