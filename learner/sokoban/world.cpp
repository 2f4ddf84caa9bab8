#include "learner/sokoban/world.hpp"


#include <algorithm>
#include <random>
#include <stdexcept>

namespace clicker::learner::sokoban {

namespace {

constexpr std::array<Cell, 4> offsets{Cell{0, -1}, Cell{0, 1}, Cell{1, 0}, Cell{-1, 0}};

Cell shifted(Cell c, ActionId m)
{
    return Cell{c.x + offsets[m].x, c.y + offsets[m].y};
}

} // namespace

std::string_view action_name(ActionId a)
{
    switch (a) {
    case action::north:
        return "north";
    case action::south:
        return "south";
    case action::east:
        return "east";
    case action::west:
        return "west";
    case action::exit:
        return "exit";
    default:
        throw std::invalid_argument("sokoban: no action " + std::to_string(a));
    }
}

World::World(Layout layout, Rewards rewards) : layout_(std::move(layout)), rewards_(rewards)
{
    if (layout_.width <= 0 || layout_.height <= 0
        || layout_.walls.size() != static_cast<std::size_t>(layout_.width * layout_.height))
        throw std::invalid_argument("sokoban world: malformed layout");
    if (layout_.is_wall(layout_.goal))
        throw std::invalid_argument("sokoban world: the goal is a wall");
    index_of_.assign(layout_.walls.size(), -1);
    for (int y = 0; y < layout_.height; ++y) {
        for (int x = 0; x < layout_.width; ++x) {
            if (!layout_.is_wall(Cell{x, y})) {
                index_of_[static_cast<std::size_t>(y * layout_.width + x)] = static_cast<int>(cells_.size());
                cells_.push_back(Cell{x, y});
            }
        }
    }
    if (cells_.size() < 2)
        throw std::invalid_argument("sokoban world: fewer than two free cells");
    for (const Cell c : layout_.box_starts) {
        if (c == layout_.goal)
            throw std::invalid_argument("sokoban world: a box start is the goal");
        box_starts_.push_back(cell_index(c));
    }
    if (layout_.box && layout_.agent && *layout_.box == *layout_.agent)
        throw std::invalid_argument("sokoban world: agent and box share a cell");

    const std::size_t n = num_states();
    next_.resize(n);
    std::vector<bool> solved(n);
    for (StateId s = 0; s < n; ++s) {
        const Cell a = agent(s);
        const Cell b = box(s);
        solved[s] = b == layout_.goal;
        for (ActionId m = 0; m < 4; ++m) {
            const Cell to = shifted(a, m);
            StateId t = s;
            if (to == b) {
                const Cell beyond = shifted(b, m);
                if (!layout_.is_wall(beyond))
                    t = state(to, beyond);
            } else if (!layout_.is_wall(to)) {
                t = state(to, b);
            }
            next_[s][m] = t;
        }
    }
    distance_ = moves_to_goal(next_, solved);
}

std::size_t World::cell_index(Cell c) const
{
    if (layout_.is_wall(c))
        throw std::invalid_argument("sokoban world: (" + std::to_string(c.x) + ", " + std::to_string(c.y)
                                    + ") is not a free cell");
    return static_cast<std::size_t>(index_of_[static_cast<std::size_t>(c.y * layout_.width + c.x)]);
}

StateId World::encode(std::size_t agent_index, std::size_t box_index) const
{
    // The agent never shares the box's cell, so each box cell has n - 1
    // agent cells: skip the box's own index.
    const std::size_t a = agent_index < box_index ? agent_index : agent_index - 1;
    return box_index * (num_cells() - 1) + a;
}

StateId World::state(Cell agent_cell, Cell box_cell) const
{
    const std::size_t a = cell_index(agent_cell);
    const std::size_t b = cell_index(box_cell);
    if (a == b)
        throw std::invalid_argument("sokoban world: agent and box share a cell");
    return encode(a, b);
}

Cell World::box(StateId s) const
{
    if (s >= num_states())
        throw std::invalid_argument("sokoban world: no state " + std::to_string(s));
    return cells_[s / (num_cells() - 1)];
}

Cell World::agent(StateId s) const
{
    if (s >= num_states())
        throw std::invalid_argument("sokoban world: no state " + std::to_string(s));
    const std::size_t b = s / (num_cells() - 1);
    const std::size_t a = s % (num_cells() - 1);
    return cells_[a < b ? a : a + 1];
}

Status World::status(StateId s) const
{
    if (box(s) == layout_.goal)
        return Status::win;
    return distance_[s] == unreachable ? Status::loss : Status::live;
}

std::vector<ActionId> World::applicable_actions(StateId s) const
{
    if (is_terminal(s))
        return {action::exit};
    return {action::north, action::south, action::east, action::west};
}

StateId World::move(StateId s, ActionId m) const
{
    if (s >= num_states() || m >= 4)
        throw std::invalid_argument("sokoban world: move out of range");
    return next_[s][m];
}

Transition World::step(StateId s, ActionId a) const
{
    const Status st = status(s);
    if (st == Status::live) {
        if (a >= 4)
            throw std::invalid_argument("sokoban world: exit is only applicable in a terminal state");
        return Transition{s, a, next_[s][a], rewards_.move, false};
    }
    if (a != action::exit)
        throw std::invalid_argument("sokoban world: a terminal state only has the exit action");
    return Transition{s, a, s, st == Status::win ? rewards_.win : rewards_.loss, true};
}

int World::distance(StateId s) const
{
    if (s >= num_states())
        throw std::invalid_argument("sokoban world: no state " + std::to_string(s));
    return distance_[s];
}

std::vector<ActionId> World::optimal_actions(StateId s) const
{
    if (is_terminal(s))
        return {action::exit};
    std::vector<ActionId> best;
    for (ActionId m = 0; m < 4; ++m) {
        if (distance_[next_[s][m]] == distance_[s] - 1)
            best.push_back(m);
    }
    return best;
}

bool World::is_optimal(StateId s, ActionId a) const
{
    const std::vector<ActionId> best = optimal_actions(s);
    return std::find(best.begin(), best.end(), a) != best.end();
}

StateId World::sample_start(Rng& rng) const
{
    if (box_starts_.empty())
        throw std::logic_error("sokoban world: the map draws no box start cell ':'");
    std::uniform_int_distribution<std::size_t> pick_box(0, box_starts_.size() - 1);
    const std::size_t b = box_starts_[pick_box(rng)];
    std::uniform_int_distribution<std::size_t> pick_agent(0, num_cells() - 2);
    const std::size_t k = pick_agent(rng);
    return encode(k < b ? k : k + 1, b);
}

std::optional<StateId> World::fixed_start() const
{
    if (!layout_.agent || !layout_.box)
        return std::nullopt;
    return state(*layout_.agent, *layout_.box);
}

std::string World::render(StateId s) const
{
    const Cell a = agent(s);
    const Cell b = box(s);
    std::string out;
    for (int y = 0; y < layout_.height; ++y) {
        for (int x = 0; x < layout_.width; ++x) {
            const Cell c{x, y};
            const bool goal = c == layout_.goal;
            if (c == b)
                out += goal ? '*' : 'B';
            else if (c == a)
                out += goal ? '+' : 'A';
            else if (goal)
                out += 'G';
            else
                out += layout_.is_wall(c) ? '#' : '.';
        }
        out += '\n';
    }
    return out;
}

std::vector<std::vector<ActionId>> applicable_table(const World& world)
{
    std::vector<std::vector<ActionId>> table(world.num_states());
    for (StateId s = 0; s < world.num_states(); ++s)
        table[s] = world.applicable_actions(s);
    return table;
}

} // namespace clicker::learner::sokoban
