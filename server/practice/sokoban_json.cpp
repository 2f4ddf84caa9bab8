#include "server/practice/sokoban_json.hpp"

namespace clicker::practice {

using nlohmann::json;
namespace sokoban = learner::sokoban;

namespace {

json cell_json(sokoban::Cell c) { return {{"x", c.x}, {"y", c.y}}; }

} // namespace

json environment_json(const sokoban::World& world)
{
    const auto& layout = world.layout();
    json walls = json::array();
    for (int y = 0; y < layout.height; ++y) {
        for (int x = 0; x < layout.width; ++x) {
            if (layout.is_wall({x, y})) {
                walls.push_back(cell_json({x, y}));
            }
        }
    }
    return {{"domain", "sokoban"},
            {"width", layout.width},
            {"height", layout.height},
            {"walls", std::move(walls)},
            {"goal", cell_json(layout.goal)}};
}

json state_json(const sokoban::World& world, learner::StateId s)
{
    return {{"agent", cell_json(world.agent(s))}, {"box", cell_json(world.box(s))}};
}

std::optional<learner::ActionId> parse_move(std::string_view name)
{
    for (learner::ActionId m = 0; m < 4; ++m) {
        if (sokoban::action_name(m) == name) {
            return m;
        }
    }
    return std::nullopt;
}

} // namespace clicker::practice
