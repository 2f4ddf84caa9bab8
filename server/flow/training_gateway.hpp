#pragma once
// The seam between the study engine (server/flow, server/participants: who
// the participant is and which phase they are in) and live training
// (server/session: the step loop). A training-type phase (training,
// tutorial, verification, practice with an agent) is run by a
// TrainingSession; the study engine tells it what to run and hears how it ended.
//
// Owned by the study engine; implemented there and set in ServerContext.
// All methods are thread-safe and never block on the disk: any storing they do
// goes through the Writer.

#include <nlohmann/json.hpp>

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

namespace clicker::flow {

// What one participant's current training-type phase asks for.
struct TrainingAssignment {
    std::string participant_id; // the participant's UUID (the key of all research data)
    int phase_index = 0;        // position in the participant's resolved flow
    std::string phase_type;     // "training", "tutorial", "verification", ...
    nlohmann::json block;       // the resolved block: docs/STUDY_FORMAT.md, "Training blocks"
    std::uint64_t seed = 0;     // the block's seed, derived from the participant's seed and phase index
    int attempt = 0;            // 0-based, for phases that allow retries (verification)
};

// How a block ended, reported by the session.
struct TrainingOutcome {
    std::string stop_reason;    // "finish_button", "step_limit", "time_limit", "learned", "abandoned", ...
    bool passed = true;         // for verification: whether the pass rule held
    nlohmann::json summary;     // steps, presses, first-optimal step, ... (stored with the phase result)
};

class TrainingGateway {
public:
    virtual ~TrainingGateway() = default;

    // The participant (by the opaque token the page holds) and their current
    // phase, if it is a training-type phase; nullopt otherwise (unknown token,
    // or the participant is in another phase).
    [[nodiscard]] virtual std::optional<TrainingAssignment> current_training(std::string_view participant_token) = 0;
    // The same, answered through `then`: where resolving the assignment takes
    // milliseconds (a language block's prior), a gateway may answer from
    // another thread. By default `then` runs in place, before this returns.
    using AssignmentFn = std::function<void(std::optional<TrainingAssignment>)>;
    virtual void current_training_then(std::string_view participant_token, AssignmentFn then)
    {
        then(current_training(participant_token));
    }

    // The session reports the end of the block; the study engine records it and
    // advances the flow. `done(ok)` runs on the writer thread after the commit.
    virtual void training_finished(const TrainingAssignment& assignment, const TrainingOutcome& outcome,
                                   std::function<void(bool ok)> done) = 0;

protected:
    TrainingGateway() = default;
    TrainingGateway(const TrainingGateway&) = default;
    TrainingGateway& operator=(const TrainingGateway&) = default;
};

} // namespace clicker::flow
