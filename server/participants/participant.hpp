#pragma once
// One participant as the flow engine holds it in memory (mirrors the
// participants, external_ids and phase_results rows of migration 0002).

#include "server/study/flow_resolver.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace clicker::flow {

struct Participant {
    std::string id;           // UUID
    std::string token;        // the cookie value
    std::string source;       // prolific, panel, direct, mturk
    std::string external_id;
    std::string study_ref;
    std::string session_ref;
    std::string return_to;
    std::uint64_t seed = 0;
    std::string status = "started"; // started, active, completed, screened_out, excluded, declined, abandoned
    int cell = -1;
    using Phases = std::vector<study::ResolvedPhase>;
    // The resolved flow (phase 0 only before assignment). Replaced whole,
    // never edited, and shared: every submit copies the participant, and the
    // flow (each block with its layout) is most of it.
    std::shared_ptr<const Phases> flow = std::make_shared<const Phases>();
    int current = 0;
    int attempt = 0;
    std::int64_t last_active_us = 0;
    bool persisted = false;   // its first row committed
    bool busy = false;        // a write for it is in flight
    std::vector<std::function<void()>> waiting; // starts that wait for the first commit
    std::map<std::pair<int, int>, std::string> accepted; // (phase, attempt) -> outcome
    std::map<int, nlohmann::json> results;                // phase -> stored result (last attempt)
    std::map<int, nlohmann::json> plates;                 // colour_vision phase -> generated plates
    [[nodiscard]] const Phases& phases() const { return *flow; }
    [[nodiscard]] bool finished() const
    {
        return status == "completed" || status == "screened_out" || status == "excluded" || status == "declined" ||
               status == "abandoned";
    }
};

} // namespace clicker::flow
