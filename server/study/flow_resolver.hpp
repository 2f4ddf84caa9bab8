#pragma once
// A participant's flow: the study's phases with sequences expanded in the
// cell's (or the seeded random) order and every condition reference
// substituted. A pure function of (study, cell, seed): stored seeds rebuild it.

#include "server/study/design.hpp"
#include "server/study/study_error.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace clicker::study {

struct Study;

struct ResolvedPhase {
    int index = 0;             // position in the flow
    std::string type;
    std::string id;            // the phase's "id" (with the sequence position appended inside sequences)
    std::string source_path;   // JSON pointer of its definition in study.json
    std::uint64_t seed = 0;    // derived from the participant's seed and the index
    // The definition with references resolved. Never edited once resolved,
    // so that participants with equal params share one copy (ParamsPool).
    std::shared_ptr<const nlohmann::json> shared_params = std::make_shared<const nlohmann::json>(nlohmann::json::object());
    [[nodiscard]] const nlohmann::json& params() const { return *shared_params; }
};

struct ResolvedFlow {
    std::vector<ResolvedPhase> phases;
    nlohmann::json orders = nlohmann::json::array(); // every order drawn: {sequence, path, entry, order}
};

[[nodiscard]] ResolvedFlow resolve_flow(const Study& study, const Cell& cell, std::uint64_t seed,
                                        std::vector<StudyError>& errors);

// The flow before assignment: only the first phase (the consent, which may
// not reference conditions) resolved.
[[nodiscard]] ResolvedPhase resolve_first_phase(const Study& study, std::uint64_t seed, std::vector<StudyError>& errors);

} // namespace clicker::study
