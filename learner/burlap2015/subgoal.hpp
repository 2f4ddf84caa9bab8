#pragma once
// The propositions the 2015 planner plans for, top-level tasks and the
// subgoals of its decomposition alike, with the heuristics SokoAStarPlanner
// attached to them.

#include "learner/cleanup/cleanup_world.hpp"

#include <cstddef>

namespace clicker::learner::burlap2015 {

struct Subgoal {
    enum class Kind { agent_in_room, agent_in_door, block_in_room, block_in_door };
    Kind kind = Kind::agent_in_room;
    std::size_t region = 0; // a room index or a door index, after kind
    std::size_t block = 0;  // only for the block kinds
};

[[nodiscard]] bool satisfied(const cleanup::CleanupWorld& world, const Subgoal& g, const cleanup::Positions& p);

// SokoAStarPlanner's heuristics, as rewards (<= 0): minus the Manhattan
// distance to the region's rectangle, where a coordinate at or beyond an edge
// costs (distance to the edge + delta); delta is 1 for rooms (the border is
// wall) and 0 for agent-to-door. For blocks: minus (agent-to-block Manhattan
// distance - 1) minus the block's distance with delta 1, for doors too.
[[nodiscard]] double heuristic(const cleanup::CleanupWorld& world, const Subgoal& g, const cleanup::Positions& p);

// The rectangle distance itself (SokoAStarPlanner.toRoomManDistance).
[[nodiscard]] int rect_distance(int x, int y, const cleanup::Rect& r, int delta) noexcept;

} // namespace clicker::learner::burlap2015
