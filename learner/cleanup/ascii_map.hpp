#pragma once
// Cleanup layouts drawn as text, for tests and debugging: '#' wall, '+' a
// one-cell door, a lower-case letter a room's floor, 'A' the agent, '0'-'9'
// blocks by index. Rows are given top (largest y) first, as one reads them.

#include "learner/cleanup/cleanup_world.hpp"
#include "learner/cleanup/layout.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace clicker::learner::cleanup {

// room_letters lists each room's floor letter in object order; a room is
// the 4-connected floor region (walls and doors separate regions) holding
// its letter, and its rectangle is that region's bounding box grown by one
// (its walls). Colours follow the letter (r red, g green, b blue, y yellow,
// m magenta). Doors are numbered bottom row first, left to right; blocks
// are named block<i> (colour red, shape chair); the agent agent0 facing
// south. Throws std::invalid_argument if the drawn walls disagree with the
// walls the rectangles and doors imply, or on ragged rows / unknown letters.
[[nodiscard]] Layout layout_from_ascii(const std::vector<std::string>& rows_top_first,
                                       std::string_view room_letters);

// The map of a world in the same alphabet (interior cells get the first
// letter of their room's colour), rows top first.
[[nodiscard]] std::vector<std::string> to_ascii(const CleanupWorld& world, const Positions& p);

} // namespace clicker::learner::cleanup
