#pragma once
// One low-level segment of the 2015 planner: BURLAP's AStar (BestFirst) with
// unit cost, run to a subgoal and then followed from the start the way
// SDPlannerPolicy.evaluateBehavior followed it. Reproduced step for step:
//  * priorities are F = g + h with g the (negative) cumulative reward and h
//    the (non-positive) heuristic; the open list is a max-heap with BURLAP's
//    tie-breaking (HashIndexedHeap);
//  * the goal is tested when a node is expanded;
//  * successors come in action-id order (north, south, east, west, pull);
//  * a successor whose key is closed is skipped unless its F is larger than
//    the closed node's, and an open node is rewired only for a larger F;
//  * the plan is written back from the goal node, keeping for each key the
//    action of its last occurrence on the path.
// Search nodes are identified by plan_key(), i.e. without the direction.

#include "learner/burlap2015/subgoal.hpp"
#include "learner/cleanup/cleanup_world.hpp"

#include <vector>

namespace clicker::learner::burlap2015 {

struct Segment {
    std::vector<cleanup::Positions> states; // the states the segment acts in, in order
    std::vector<ActionId> actions;          // actions[i] is taken in states[i]
    cleanup::Positions end;                 // where the segment ends (satisfies the subgoal)
};

// `world` must be the planning world (pull enabled, no noop). Throws
// std::runtime_error if the subgoal is unreachable (BURLAP threw
// PlanningFailedException).
[[nodiscard]] Segment astar_segment(const cleanup::CleanupWorld& world, const cleanup::Positions& start,
                                    const Subgoal& goal);

} // namespace clicker::learner::burlap2015
