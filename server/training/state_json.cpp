#include "server/training/state_json.hpp"

#include "learner/cleanup/cleanup_world.hpp"

namespace clicker::training {

namespace {
nlohmann::json rect_json(const learner::cleanup::Rect& r)
{
    return {{"left", r.left}, {"right", r.right}, {"bottom", r.bottom}, {"top", r.top}};
}
} // namespace

nlohmann::json layout_json(const learner::cleanup::Layout& layout)
{
    nlohmann::json rooms = nlohmann::json::array();
    for (const auto& room : layout.rooms) {
        nlohmann::json r = rect_json(room.bounds);
        r["name"] = room.name;
        r["color"] = room.color;
        rooms.push_back(std::move(r));
    }
    nlohmann::json doors = nlohmann::json::array();
    for (const auto& door : layout.doors) {
        nlohmann::json d = rect_json(door.bounds);
        d["name"] = door.name;
        doors.push_back(std::move(d));
    }
    nlohmann::json blocks = nlohmann::json::array();
    for (const auto& block : layout.blocks) {
        blocks.push_back({{"name", block.name}, {"color", block.color}, {"shape", block.shape}});
    }
    return {{"width", layout.width}, {"height", layout.height}, {"rooms", rooms}, {"doors", doors}, {"blocks", blocks}};
}

nlohmann::json positions_json(const learner::cleanup::Positions& p)
{
    nlohmann::json blocks = nlohmann::json::array();
    for (std::size_t i = 0; i < p.block_x.size(); ++i) {
        blocks.push_back({{"x", p.block_x[i]}, {"y", p.block_y[i]}});
    }
    return {{"agent", {{"x", p.agent_x}, {"y", p.agent_y}, {"direction", std::string(learner::cleanup::direction_name(p.direction))}}},
            {"blocks", blocks}};
}

} // namespace clicker::training
