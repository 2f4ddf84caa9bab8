#pragma once
// What a simulated participant submits for a page that is not a training
// block (docs/PARTICIPANT_API.md, "POST /api/phases/<index>"), from the
// phase as GET /api/flow shows it: random but valid answers, so surveys are
// stored as a real participant's would be.

#include "learner/core/types.hpp"

#include <nlohmann/json.hpp>

namespace clicker::simulate {

struct PageChoices {
    bool agree = true;             // consent
    bool sees_colours = true;      // colour_vision: reads every plate and names every swatch
    double time_on_page_ms = 0.0;
};

// The submission body for `phase` (the view's "phase" object).
[[nodiscard]] nlohmann::json answer_phase(const nlohmann::json& phase, const PageChoices& choices, learner::Rng& rng);

} // namespace clicker::simulate
