#include "learner/cleanup/goal_task.hpp"

#include <stdexcept>

namespace clicker::learner::cleanup {

namespace {

constexpr std::string_view agent_in_room_name = "agentInRoom";
constexpr std::string_view block_in_room_name = "blockInRoom";
constexpr std::string_view conjunction = " & ";

std::string spell(const Layout& layout, const Literal& l)
{
    if (l.predicate == Predicate::agent_in_room) {
        return std::string(agent_in_room_name) + "(" + layout.agent.name + ", " + layout.rooms[l.room].name + ")";
    }
    return std::string(block_in_room_name) + "(" + layout.blocks[l.block].name + ", " + layout.rooms[l.room].name +
           ")";
}

Literal parse_literal(const Layout& layout, std::string_view text)
{
    const auto fail = [&](const std::string& why) -> Literal {
        throw std::invalid_argument("cleanup task '" + std::string(text) + "': " + why);
    };
    const std::size_t open = text.find('(');
    const std::size_t comma = text.find(", ");
    if (open == std::string_view::npos || comma == std::string_view::npos || comma < open || text.empty() ||
        text.back() != ')') {
        return fail("expected predicate(object, room)");
    }
    const std::string_view predicate = text.substr(0, open);
    const std::string_view object = text.substr(open + 1, comma - open - 1);
    const std::string_view room_name = text.substr(comma + 2, text.size() - comma - 3);

    Literal l;
    bool room_found = false;
    for (std::size_t r = 0; r < layout.rooms.size(); ++r) {
        if (layout.rooms[r].name == room_name) {
            l.room = r;
            room_found = true;
        }
    }
    if (!room_found) {
        return fail("no room named '" + std::string(room_name) + "'");
    }
    if (predicate == agent_in_room_name) {
        if (object != layout.agent.name) {
            return fail("the agent is named '" + layout.agent.name + "'");
        }
        l.predicate = Predicate::agent_in_room;
        return l;
    }
    if (predicate == block_in_room_name) {
        for (std::size_t b = 0; b < layout.blocks.size(); ++b) {
            if (layout.blocks[b].name == object) {
                l.predicate = Predicate::block_in_room;
                l.block = b;
                return l;
            }
        }
        return fail("no block named '" + std::string(object) + "'");
    }
    return fail("unknown predicate '" + std::string(predicate) + "'");
}

} // namespace

GoalTask::GoalTask(const Layout& layout, std::vector<Literal> literals) : literals_(std::move(literals))
{
    if (literals_.empty()) {
        throw std::invalid_argument("cleanup task: needs at least one literal");
    }
    for (const Literal& l : literals_) {
        if (l.room >= layout.rooms.size()) {
            throw std::invalid_argument("cleanup task: room index " + std::to_string(l.room) + " out of range");
        }
        if (l.predicate == Predicate::block_in_room && l.block >= layout.blocks.size()) {
            throw std::invalid_argument("cleanup task: block index " + std::to_string(l.block) + " out of range");
        }
        if (!name_.empty()) {
            name_ += conjunction;
        }
        name_ += spell(layout, l);
    }
}

GoalTask GoalTask::parse(const Layout& layout, std::string_view name)
{
    std::vector<Literal> literals;
    while (true) {
        const std::size_t at = name.find(conjunction);
        literals.push_back(parse_literal(layout, name.substr(0, at)));
        if (at == std::string_view::npos) {
            break;
        }
        name.remove_prefix(at + conjunction.size());
    }
    return GoalTask(layout, std::move(literals));
}

bool GoalTask::satisfied(const CleanupWorld& world, const Positions& p) const
{
    for (const Literal& l : literals_) {
        const bool holds = l.predicate == Predicate::agent_in_room ? world.agent_in_room(p, l.room)
                                                                   : world.block_in_room(p, l.block, l.room);
        if (!holds) {
            return false;
        }
    }
    return true;
}

std::vector<GoalTask> hypothesis_space(const CleanupWorld& world, const Positions& start)
{
    std::vector<GoalTask> out;
    const Layout& layout = world.layout();
    for (std::size_t r = 0; r < layout.rooms.size(); ++r) {
        if (!world.agent_in_room(start, r)) {
            out.emplace_back(layout, std::vector<Literal>{{Predicate::agent_in_room, 0, r}});
        }
    }
    for (std::size_t b = 0; b < layout.blocks.size(); ++b) {
        for (std::size_t r = 0; r < layout.rooms.size(); ++r) {
            if (!world.block_in_room(start, b, r)) {
                out.emplace_back(layout, std::vector<Literal>{{Predicate::block_in_room, b, r}});
            }
        }
    }
    return out;
}

} // namespace clicker::learner::cleanup
