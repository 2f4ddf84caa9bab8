#include "learner/burlap2015/region_graph.hpp"

#include <deque>
#include <optional>
#include <stdexcept>

namespace clicker::learner::burlap2015 {

namespace {

bool intersect(const cleanup::Rect& a, const cleanup::Rect& b)
{
    return b.top >= a.bottom && b.bottom <= a.top && b.right >= a.left && b.left <= a.right;
}

} // namespace

RegionGraph::RegionGraph(const cleanup::CleanupWorld& world) : world_(&world)
{
    const cleanup::Layout& layout = world.layout();
    room_door_.assign(layout.rooms.size(), std::vector<char>(layout.doors.size(), 0));
    for (std::size_t r = 0; r < layout.rooms.size(); ++r) {
        for (std::size_t d = 0; d < layout.doors.size(); ++d) {
            room_door_[r][d] = intersect(layout.rooms[r].bounds, layout.doors[d].bounds) ? 1 : 0;
        }
    }
}

bool RegionGraph::connected(std::size_t room, std::size_t door) const
{
    return room_door_.at(room).at(door) != 0;
}

Region RegionGraph::region_of(int x, int y) const
{
    if (const auto room = world_->room_containing(x, y)) {
        return Region{false, *room};
    }
    if (const auto door = world_->door_containing(x, y)) {
        return Region{true, *door};
    }
    throw std::invalid_argument("burlap2015: a point in no room and no door");
}

std::vector<Region> RegionGraph::route(Region from, Region to) const
{
    const std::size_t num_rooms = room_door_.size();
    const std::size_t num_doors = num_rooms == 0 ? 0 : room_door_[0].size();
    const auto id = [&](Region r) { return r.is_door ? num_rooms + r.index : r.index; };

    std::vector<std::optional<std::size_t>> parent(num_rooms + num_doors);
    std::vector<char> seen(num_rooms + num_doors, 0);
    std::deque<Region> queue{from};
    seen[id(from)] = 1;
    bool found = false;
    while (!queue.empty()) {
        const Region cur = queue.front();
        queue.pop_front();
        if (cur == to) {
            found = true;
            break;
        }
        std::vector<Region> next;
        if (!cur.is_door) {
            for (std::size_t d = 0; d < num_doors; ++d) {
                if (room_door_[cur.index][d] != 0) {
                    next.push_back(Region{true, d});
                }
            }
        } else {
            for (std::size_t r = 0; r < num_rooms; ++r) {
                if (room_door_[r][cur.index] != 0) {
                    next.push_back(Region{false, r});
                }
            }
        }
        for (const Region n : next) {
            if (seen[id(n)] == 0) {
                seen[id(n)] = 1;
                parent[id(n)] = id(cur);
                queue.push_back(n);
            }
        }
    }
    if (!found) {
        throw std::runtime_error("burlap2015: the goal region is unreachable");
    }
    std::vector<Region> path;
    for (std::size_t cur = id(to); cur != id(from); cur = *parent[cur]) {
        path.push_back(cur >= num_rooms ? Region{true, cur - num_rooms} : Region{false, cur});
    }
    return {path.rbegin(), path.rend()};
}

} // namespace clicker::learner::burlap2015
