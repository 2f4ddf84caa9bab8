#pragma once
// The Cleanup world as the page draws it (docs/PROTOCOL.md, "welcome" and "step").

#include "learner/cleanup/layout.hpp"

#include <nlohmann/json.hpp>

namespace clicker::training {

[[nodiscard]] nlohmann::json layout_json(const learner::cleanup::Layout& layout);
[[nodiscard]] nlohmann::json positions_json(const learner::cleanup::Positions& positions);

} // namespace clicker::training
