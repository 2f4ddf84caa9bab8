#pragma once
// What a simulated participant submits for a page that is not a training
// block (docs/PARTICIPANT_API.md, "POST /api/phases/<index>"), from the
// phase as GET /api/flow shows it: random but valid answers from the phase's
// kind (server/phases/), so surveys are stored as a real participant's would be.

#include "server/study/phase_kind.hpp"
#include "learner/core/types.hpp"

#include <nlohmann/json.hpp>

namespace clicker::simulate {

// The submission body for `phase` (the view's "phase" object).
[[nodiscard]] nlohmann::json answer_phase(const study::PhaseCatalog& kinds, const nlohmann::json& phase,
                                          const study::SimulatedReader& reader, learner::Rng& rng);

} // namespace clicker::simulate
