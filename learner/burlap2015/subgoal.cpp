#include "learner/burlap2015/subgoal.hpp"

#include <cstdlib>

namespace clicker::learner::burlap2015 {

bool satisfied(const cleanup::CleanupWorld& world, const Subgoal& g, const cleanup::Positions& p)
{
    switch (g.kind) {
    case Subgoal::Kind::agent_in_room:
        return world.agent_in_room(p, g.region);
    case Subgoal::Kind::agent_in_door:
        return world.agent_in_door(p, g.region);
    case Subgoal::Kind::block_in_room:
        return world.block_in_room(p, g.block, g.region);
    case Subgoal::Kind::block_in_door:
        return world.block_in_door(p, g.block, g.region);
    }
    return false;
}

int rect_distance(int x, int y, const cleanup::Rect& r, int delta) noexcept
{
    int dist = 0;
    if (x <= r.left) {
        dist += r.left - x + delta;
    } else if (x >= r.right) {
        dist += x - r.right + delta;
    }
    if (y <= r.bottom) {
        dist += r.bottom - y + delta;
    } else if (y >= r.top) {
        dist += y - r.top + delta;
    }
    return dist;
}

double heuristic(const cleanup::CleanupWorld& world, const Subgoal& g, const cleanup::Positions& p)
{
    const cleanup::Layout& layout = world.layout();
    switch (g.kind) {
    case Subgoal::Kind::agent_in_room:
        return -rect_distance(p.agent_x, p.agent_y, layout.rooms[g.region].bounds, 1);
    case Subgoal::Kind::agent_in_door:
        return -rect_distance(p.agent_x, p.agent_y, layout.doors[g.region].bounds, 0);
    case Subgoal::Kind::block_in_room:
    case Subgoal::Kind::block_in_door: {
        const int bx = p.block_x[g.block];
        const int by = p.block_y[g.block];
        const cleanup::Rect& r = g.kind == Subgoal::Kind::block_in_room ? layout.rooms[g.region].bounds
                                                                         : layout.doors[g.region].bounds;
        const int to_block = std::abs(p.agent_x - bx) + std::abs(p.agent_y - by) - 1;
        return -(to_block + rect_distance(bx, by, r, 1));
    }
    }
    return 0.0;
}

} // namespace clicker::learner::burlap2015
