#pragma once
// The abstract level of the 2015 planner (SokoAMDP): the agent is in a region
// (a room, or a door when no room's interior holds it), rooms connect to the
// doors whose rectangles touch theirs, and a breadth-first search finds the
// region sequence. Actions are tried as BURLAP grounded them: gotoDoor(d) in
// door order, then gotoRoom(r) in room order, so among equally short routes
// the first one in that order wins.

#include "learner/cleanup/cleanup_world.hpp"

#include <cstddef>
#include <vector>

namespace clicker::learner::burlap2015 {

struct Region {
    bool is_door = false;
    std::size_t index = 0;

    friend bool operator==(const Region&, const Region&) = default;
};

class RegionGraph {
public:
    explicit RegionGraph(const cleanup::CleanupWorld& world);

    // The room whose interior holds (x, y), else the door that holds it.
    // Throws std::invalid_argument if neither does.
    [[nodiscard]] Region region_of(int x, int y) const;

    // The regions entered after `from`, in order, on the BFS route to `to`
    // (empty when from == to). Throws std::runtime_error if unreachable.
    [[nodiscard]] std::vector<Region> route(Region from, Region to) const;

    [[nodiscard]] bool connected(std::size_t room, std::size_t door) const;

private:
    const cleanup::CleanupWorld* world_;
    std::vector<std::vector<char>> room_door_; // [room][door]: rectangles intersect
};

} // namespace clicker::learner::burlap2015
