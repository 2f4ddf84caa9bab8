#pragma once
// Sokoban on the wire (web/js/training/sokoban_renderer.js):
//   environment {"domain":"sokoban","width","height","walls":[{"x","y"}],"goal":{"x","y"}}
//   state       {"agent":{"x","y"},"box":{"x","y"}}
// with the coordinates of learner/sokoban/layout.hpp (y grows south), and
// the move names north/south/east/west (up/down/right/left on screen).

#include "learner/core/types.hpp"
#include "learner/sokoban/world.hpp"

#include <nlohmann/json.hpp>

#include <optional>
#include <string_view>

namespace clicker::practice {

[[nodiscard]] nlohmann::json environment_json(const learner::sokoban::World& world);
[[nodiscard]] nlohmann::json state_json(const learner::sokoban::World& world, learner::StateId s);

// One of the four moves by name; nullopt for anything else (exit included).
[[nodiscard]] std::optional<learner::ActionId> parse_move(std::string_view name);

} // namespace clicker::practice
