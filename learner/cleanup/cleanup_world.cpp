#include "learner/cleanup/cleanup_world.hpp"

#include <array>
#include <set>
#include <stdexcept>
#include <string>

namespace clicker::learner::cleanup {

namespace {

constexpr std::array<std::string_view, num_actions> action_names{"north", "south", "east", "west", "pull", "noop"};
constexpr std::array<std::string_view, 4> direction_names{"north", "south", "east", "west"};

// Movement deltas of the four moves, indexed by action id.
constexpr std::array<int, 4> move_dx{0, 0, 1, -1};
constexpr std::array<int, 4> move_dy{1, -1, 0, 0};
constexpr std::array<Direction, 4> move_facing{Direction::north, Direction::south, Direction::east,
                                               Direction::west};

bool closed_contains(const Rect& r, int x, int y) noexcept
{
    return x >= r.left && x <= r.right && y >= r.bottom && y <= r.top;
}

bool interior_contains(const Rect& r, int x, int y) noexcept
{
    return x > r.left && x < r.right && y > r.bottom && y < r.top;
}

bool on_border(const Rect& r, int x, int y) noexcept
{
    return ((x == r.left || x == r.right) && y >= r.bottom && y <= r.top) ||
           ((y == r.bottom || y == r.top) && x >= r.left && x <= r.right);
}

void check_rect(const Rect& r, int width, int height, const std::string& what)
{
    if (r.left > r.right || r.bottom > r.top) {
        throw std::invalid_argument(what + ": needs left <= right and bottom <= top");
    }
    if (r.left < 0 || r.bottom < 0 || r.right >= width || r.top >= height) {
        throw std::invalid_argument(what + ": rectangle leaves the " + std::to_string(width) + "x" +
                                    std::to_string(height) + " grid");
    }
}

void check_unique(std::set<std::string>& seen, const std::string& name, const std::string& what)
{
    if (name.empty()) {
        throw std::invalid_argument(what + ": empty name");
    }
    if (!seen.insert(name).second) {
        throw std::invalid_argument(what + ": duplicate name '" + name + "'");
    }
}

} // namespace

std::string_view action_name(ActionId a)
{
    if (a >= num_actions) {
        throw std::invalid_argument("cleanup action id " + std::to_string(a) + " out of range");
    }
    return action_names[a];
}

std::optional<ActionId> parse_action(std::string_view name)
{
    for (ActionId a = 0; a < num_actions; ++a) {
        if (action_names[a] == name) {
            return a;
        }
    }
    return std::nullopt;
}

std::string_view direction_name(Direction d) { return direction_names.at(static_cast<std::size_t>(d)); }

std::optional<Direction> parse_direction(std::string_view name)
{
    for (std::size_t i = 0; i < direction_names.size(); ++i) {
        if (direction_names[i] == name) {
            return static_cast<Direction>(i);
        }
    }
    return std::nullopt;
}

CleanupWorld::CleanupWorld(Layout layout, WorldOptions options) : layout_(std::move(layout)), options_(options)
{
    const int w = layout_.width;
    const int h = layout_.height;
    // 4096 x 4096 keeps cell indices well inside int and state keys packable.
    if (w <= 0 || h <= 0 || w > 4096 || h > 4096) {
        throw std::invalid_argument("cleanup layout: grid must be between 1x1 and 4096x4096, got " +
                                    std::to_string(w) + "x" + std::to_string(h));
    }
    if (layout_.rooms.empty()) {
        throw std::invalid_argument("cleanup layout: needs at least one room");
    }
    std::set<std::string> names;
    for (const Room& r : layout_.rooms) {
        check_unique(names, r.name, "cleanup room");
        check_rect(r.bounds, w, h, "cleanup room '" + r.name + "'");
    }
    for (const Door& d : layout_.doors) {
        check_unique(names, d.name, "cleanup door");
        check_rect(d.bounds, w, h, "cleanup door '" + d.name + "'");
    }
    for (const Block& b : layout_.blocks) {
        check_unique(names, b.name, "cleanup block");
    }
    check_unique(names, layout_.agent.name, "cleanup agent");

    const std::size_t cells = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
    closed_room_of_cell_.assign(cells, -1);
    wall_.assign(layout_.rooms.size() * cells, 0);
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            const std::size_t c = cell(x, y);
            if (const auto room = room_containing_closed(x, y)) {
                closed_room_of_cell_[c] = static_cast<int>(*room);
            }
            const bool door = door_containing(x, y).has_value();
            for (std::size_t r = 0; r < layout_.rooms.size(); ++r) {
                wall_[r * cells + c] = (!door && on_border(layout_.rooms[r].bounds, x, y)) ? 1 : 0;
            }
        }
    }

    // Objects must stand where the dynamics can hold them: inside a room, off
    // that room's walls, one per cell.
    std::set<std::pair<int, int>> occupied;
    const auto check_object = [&](int x, int y, const std::string& what) {
        if (!in_grid(x, y)) {
            throw std::invalid_argument(what + " at (" + std::to_string(x) + ", " + std::to_string(y) +
                                        ") is outside the grid");
        }
        const int room = closed_room_of_cell_[cell(x, y)];
        if (room < 0 || wall_[static_cast<std::size_t>(room) * cells + cell(x, y)] != 0) {
            throw std::invalid_argument(what + " at (" + std::to_string(x) + ", " + std::to_string(y) +
                                        ") is not on a free cell of a room");
        }
        if (!occupied.insert({x, y}).second) {
            throw std::invalid_argument(what + " at (" + std::to_string(x) + ", " + std::to_string(y) +
                                        ") shares its cell with another object");
        }
    };
    check_object(layout_.agent.x, layout_.agent.y, "cleanup agent '" + layout_.agent.name + "'");
    for (const Block& b : layout_.blocks) {
        check_object(b.x, b.y, "cleanup block '" + b.name + "'");
    }
}

Positions CleanupWorld::start() const
{
    Positions p;
    p.agent_x = layout_.agent.x;
    p.agent_y = layout_.agent.y;
    p.direction = layout_.agent.direction;
    for (const Block& b : layout_.blocks) {
        p.block_x.push_back(b.x);
        p.block_y.push_back(b.y);
    }
    return p;
}

bool CleanupWorld::in_grid(int x, int y) const noexcept
{
    return x >= 0 && y >= 0 && x < layout_.width && y < layout_.height;
}

std::size_t CleanupWorld::cell(int x, int y) const noexcept
{
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(layout_.width) + static_cast<std::size_t>(x);
}

std::optional<std::size_t> CleanupWorld::room_containing(int x, int y) const
{
    for (std::size_t r = 0; r < layout_.rooms.size(); ++r) {
        if (interior_contains(layout_.rooms[r].bounds, x, y)) {
            return r;
        }
    }
    return std::nullopt;
}

std::optional<std::size_t> CleanupWorld::room_containing_closed(int x, int y) const
{
    for (std::size_t r = 0; r < layout_.rooms.size(); ++r) {
        if (closed_contains(layout_.rooms[r].bounds, x, y)) {
            return r;
        }
    }
    return std::nullopt;
}

std::optional<std::size_t> CleanupWorld::door_containing(int x, int y) const
{
    for (std::size_t d = 0; d < layout_.doors.size(); ++d) {
        if (closed_contains(layout_.doors[d].bounds, x, y)) {
            return d;
        }
    }
    return std::nullopt;
}

bool CleanupWorld::wall_at(std::size_t room, int x, int y) const
{
    if (room >= layout_.rooms.size()) {
        throw std::invalid_argument("cleanup room index " + std::to_string(room) + " out of range");
    }
    return on_border(layout_.rooms[room].bounds, x, y) && !door_containing(x, y).has_value();
}

std::optional<std::size_t> CleanupWorld::block_at(const Positions& p, int x, int y) const
{
    check_positions(p);
    const int b = block_at_xy(p.block_x, p.block_y, x, y);
    if (b < 0) {
        return std::nullopt;
    }
    return static_cast<std::size_t>(b);
}

bool CleanupWorld::agent_in_room(const Positions& p, std::size_t room) const
{
    return interior_contains(layout_.rooms.at(room).bounds, p.agent_x, p.agent_y);
}

bool CleanupWorld::block_in_room(const Positions& p, std::size_t block, std::size_t room) const
{
    return interior_contains(layout_.rooms.at(room).bounds, p.block_x.at(block), p.block_y.at(block));
}

bool CleanupWorld::agent_in_door(const Positions& p, std::size_t door) const
{
    return closed_contains(layout_.doors.at(door).bounds, p.agent_x, p.agent_y);
}

bool CleanupWorld::block_in_door(const Positions& p, std::size_t block, std::size_t door) const
{
    return closed_contains(layout_.doors.at(door).bounds, p.block_x.at(block), p.block_y.at(block));
}

std::size_t CleanupWorld::room_index(std::string_view name) const
{
    for (std::size_t r = 0; r < layout_.rooms.size(); ++r) {
        if (layout_.rooms[r].name == name) {
            return r;
        }
    }
    throw std::invalid_argument("cleanup: no room named '" + std::string(name) + "'");
}

std::size_t CleanupWorld::door_index(std::string_view name) const
{
    for (std::size_t d = 0; d < layout_.doors.size(); ++d) {
        if (layout_.doors[d].name == name) {
            return d;
        }
    }
    throw std::invalid_argument("cleanup: no door named '" + std::string(name) + "'");
}

std::size_t CleanupWorld::block_index(std::string_view name) const
{
    for (std::size_t b = 0; b < layout_.blocks.size(); ++b) {
        if (layout_.blocks[b].name == name) {
            return b;
        }
    }
    throw std::invalid_argument("cleanup: no block named '" + std::string(name) + "'");
}

bool CleanupWorld::blocked(int room, int x, int y) const noexcept
{
    if (!in_grid(x, y)) {
        return true;
    }
    if (room < 0) {
        return false; // no room holds the agent: no walls (BURLAP would crash here)
    }
    const std::size_t cells = static_cast<std::size_t>(layout_.width) * static_cast<std::size_t>(layout_.height);
    return wall_[static_cast<std::size_t>(room) * cells + cell(x, y)] != 0;
}

int CleanupWorld::block_at_xy(std::span<const int> bx, std::span<const int> by, int x, int y) noexcept
{
    for (std::size_t b = 0; b < bx.size(); ++b) {
        if (bx[b] == x && by[b] == y) {
            return static_cast<int>(b);
        }
    }
    return -1;
}

int CleanupWorld::pull_candidate(int ax, int ay, std::span<const int> bx, std::span<const int> by) const noexcept
{
    const int room = in_grid(ax, ay) ? closed_room_of_cell_[cell(ax, ay)] : -1;
    // BURLAP tests N, S, E, W and takes the first adjacent block that has a
    // wall or another block right behind it.
    for (std::size_t m = 0; m < 4; ++m) {
        const int behind_x = ax + 2 * move_dx[m];
        const int behind_y = ay + 2 * move_dy[m];
        // Off-grid is not a wall here, as in BURLAP (only the move rule adds the grid edge).
        const bool wall = in_grid(behind_x, behind_y) && blocked(room, behind_x, behind_y);
        if (wall || block_at_xy(bx, by, behind_x, behind_y) >= 0) {
            const int b = block_at_xy(bx, by, ax + move_dx[m], ay + move_dy[m]);
            if (b >= 0) {
                return b;
            }
        }
    }
    return -1;
}

void CleanupWorld::check_positions(const Positions& p) const
{
    if (p.block_x.size() != layout_.blocks.size() || p.block_y.size() != layout_.blocks.size()) {
        throw std::invalid_argument("cleanup positions: expected " + std::to_string(layout_.blocks.size()) +
                                    " blocks, got " + std::to_string(p.block_x.size()) + "/" +
                                    std::to_string(p.block_y.size()));
    }
}

std::optional<std::size_t> CleanupWorld::block_to_pull(const Positions& p) const
{
    check_positions(p);
    const int b = pull_candidate(p.agent_x, p.agent_y, p.block_x, p.block_y);
    if (b < 0) {
        return std::nullopt;
    }
    return static_cast<std::size_t>(b);
}

bool CleanupWorld::applicable(const Positions& p, ActionId a) const
{
    check_positions(p);
    if (a < 4) {
        return true;
    }
    if (a == id(Action::pull)) {
        return options_.pull_enabled && pull_candidate(p.agent_x, p.agent_y, p.block_x, p.block_y) >= 0;
    }
    if (a == id(Action::noop)) {
        return options_.noop_enabled;
    }
    return false;
}

std::vector<ActionId> CleanupWorld::applicable_actions(const Positions& p) const
{
    std::vector<ActionId> out;
    for (ActionId a = 0; a < num_actions; ++a) {
        if (applicable(p, a)) {
            out.push_back(a);
        }
    }
    return out;
}

bool CleanupWorld::step(int& agent_x, int& agent_y, std::span<int> block_x, std::span<int> block_y, ActionId a,
                        Direction& facing) const
{
    if (a < 4) {
        const int room = in_grid(agent_x, agent_y) ? closed_room_of_cell_[cell(agent_x, agent_y)] : -1;
        const int nx = agent_x + move_dx[a];
        const int ny = agent_y + move_dy[a];
        bool moves = false;
        const int pushed = block_at_xy(block_x, block_y, nx, ny);
        if (pushed >= 0) {
            const int bx = nx + move_dx[a];
            const int by = ny + move_dy[a];
            if (!blocked(room, bx, by) && block_at_xy(block_x, block_y, bx, by) < 0) {
                block_x[static_cast<std::size_t>(pushed)] = bx;
                block_y[static_cast<std::size_t>(pushed)] = by;
                moves = true;
            }
        } else {
            moves = !blocked(room, nx, ny);
        }
        if (moves) {
            agent_x = nx;
            agent_y = ny;
        }
        facing = move_facing[a]; // turns even when blocked
        return true;
    }
    if (a == id(Action::pull)) {
        if (!options_.pull_enabled) {
            return false;
        }
        const int b = pull_candidate(agent_x, agent_y, block_x, block_y);
        if (b < 0) {
            return false;
        }
        const auto bi = static_cast<std::size_t>(b);
        const int old_ax = agent_x;
        const int old_ay = agent_y;
        agent_x = block_x[bi];
        agent_y = block_y[bi];
        block_x[bi] = old_ax;
        block_y[bi] = old_ay;
        // The agent faces where the block went, i.e. back at the block.
        if (agent_y > old_ay) {
            facing = Direction::south;
        } else if (agent_y < old_ay) {
            facing = Direction::north;
        } else if (agent_x > old_ax) {
            facing = Direction::west;
        } else {
            facing = Direction::east;
        }
        return true;
    }
    if (a == id(Action::noop)) {
        return options_.noop_enabled;
    }
    return false;
}

Positions CleanupWorld::apply(const Positions& p, ActionId a) const
{
    check_positions(p);
    Positions next = p;
    if (!step(next.agent_x, next.agent_y, next.block_x, next.block_y, a, next.direction)) {
        throw std::invalid_argument("cleanup: action " +
                                    (a < num_actions ? std::string(action_names[a]) : std::to_string(a)) +
                                    " is not applicable here");
    }
    return next;
}

} // namespace clicker::learner::cleanup
