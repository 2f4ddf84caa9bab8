#pragma once
// One participant as the flow engine holds it in memory (mirrors the
// participants, external_ids and phase_results rows of migration 0002).

#include "server/study/flow_resolver.hpp"
#include "server/study/phase_kind.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace clicker::flow {

// Where a participant stands in the study (participants.status).
enum class Status { started, active, completed, screened_out, excluded, declined, abandoned };
[[nodiscard]] std::string_view to_string(Status status);
[[nodiscard]] std::optional<Status> parse_status(std::string_view text);

// The numeric members of a stored result's "summary" object, by name.
using SummaryNumbers = std::map<std::string, double, std::less<>>;
[[nodiscard]] SummaryNumbers summary_numbers_of(const nlohmann::json& result);

struct Participant {
    std::string id;           // UUID
    std::string token_digest; // of the cookie value: what the database keeps (auth::token_digest)
    std::string token;        // the cookie value itself, only in the process that issued it
    std::string source;       // prolific, panel, direct, mturk
    std::string external_id;
    std::string study_ref;
    std::string session_ref;
    std::string return_to;
    std::uint64_t seed = 0;
    Status status = Status::started;
    int cell = -1;
    int preview_cell = -1; // >= 0: a researcher's preview of this cell (never counted, not exported)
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
    std::map<std::pair<int, int>, study::PhaseOutcome> accepted; // (phase, attempt) -> outcome
    // phase -> the numbers of its stored result's summary (last attempt):
    // all the bonus rules read of it (bonuses.hpp). The whole result is in
    // phase_results; a tree of it per participant was most of their memory.
    std::map<int, SummaryNumbers> summary_numbers;
    [[nodiscard]] const Phases& phases() const { return *flow; }
    [[nodiscard]] bool preview() const { return preview_cell >= 0; }
    [[nodiscard]] bool finished() const { return status != Status::started && status != Status::active; }
};

} // namespace clicker::flow
