#include "server/simulate/sokoban_judge.hpp"

#include <stdexcept>

namespace clicker::simulate {

namespace ls = learner::sokoban;
using nlohmann::json;

namespace {

// suggestible_actions() counts on the four moves being the ids before exit.
static_assert(ls::action::north < 4 && ls::action::south < 4 && ls::action::east < 4 && ls::action::west < 4 &&
              ls::action::exit == 4);

std::optional<ls::Cell> parse_cell(const json& c)
{
    if (!c.is_object() || !c.value("x", json()).is_number_integer() || !c.value("y", json()).is_number_integer()) {
        return std::nullopt;
    }
    return ls::Cell{c["x"].get<int>(), c["y"].get<int>()};
}

} // namespace

std::optional<ls::Layout> parse_sokoban_environment(const json& environment)
{
    if (!environment.is_object() || !environment.value("width", json()).is_number_integer() ||
        !environment.value("height", json()).is_number_integer() || !environment.value("walls", json()).is_array()) {
        return std::nullopt;
    }
    ls::Layout l;
    l.width = environment["width"].get<int>();
    l.height = environment["height"].get<int>();
    if (l.width <= 0 || l.height <= 0 || l.width > 64 || l.height > 64) {
        return std::nullopt;
    }
    l.walls.assign(static_cast<std::size_t>(l.width * l.height), false);
    for (const auto& w : environment["walls"]) {
        const auto c = parse_cell(w);
        if (!c || c->x < 0 || c->y < 0 || c->x >= l.width || c->y >= l.height) {
            return std::nullopt;
        }
        l.walls[static_cast<std::size_t>(c->y * l.width + c->x)] = true;
    }
    const auto goal = parse_cell(environment.value("goal", json()));
    if (!goal) {
        return std::nullopt;
    }
    l.goal = *goal;
    return l;
}

SokobanJudge::SokobanJudge(std::shared_ptr<const ls::World> world) : world_(std::move(world)) {}

std::optional<learner::StateId> SokobanJudge::shown_state(const json& state) const
{
    if (!state.is_object()) {
        return std::nullopt;
    }
    const auto agent = parse_cell(state.value("agent", json()));
    const auto box = parse_cell(state.value("box", json()));
    if (!agent || !box) {
        return std::nullopt;
    }
    try {
        return world_->state(*agent, *box);
    } catch (const std::invalid_argument&) {
        return std::nullopt; // a wall, off the map, or agent on the box: not a state of this maze
    }
}

std::optional<learner::ActionId> SokobanJudge::action_of(const std::string& name) const
{
    for (learner::ActionId a = 0; a < ls::action::count; ++a) {
        if (ls::action_name(a) == name) {
            return a;
        }
    }
    return std::nullopt;
}

std::string SokobanJudge::action_name(learner::ActionId a) const { return std::string(ls::action_name(a)); }

std::optional<bool> SokobanJudge::judge(learner::StateId s, learner::ActionId a) const
{
    if (world_->is_terminal(s)) {
        return std::nullopt;
    }
    return world_->is_optimal(s, a);
}

int SokobanJudge::progress(int so_far, const JudgedStep&) const { return so_far; }

} // namespace clicker::simulate
