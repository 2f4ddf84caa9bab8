#pragma once
// The participant flow at run time: every participant's state lives here in
// memory (one mutex; each operation is short and never touches the disk) and
// is persisted through the Writer. Answers reach the caller only after the
// transaction committed. `restore` rebuilds the registry from SQLite at
// start-up, so a restart loses nothing.
//
// Views (what GET /api/flow answers) are JSON; docs/PARTICIPANT_API.md.

#include "server/flow/training_gateway.hpp"
#include "server/participants/identity.hpp"
#include "server/participants/participant.hpp"
#include "server/session/id_source.hpp"
#include "server/study/flow_resolver.hpp"
#include "server/study/study.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace SQLite {
class Database;
}

namespace clicker::storage {
class Writer;
}

namespace clicker::flow {

// An answer to the page: HTTP status and JSON body; `token` set when a cookie must be set.
struct Reply {
    int status = 200;
    nlohmann::json body;
    std::string token;
};
using ReplyFn = std::function<void(Reply)>;



class FlowEngine final : public TrainingGateway {
public:
    using Clock = std::function<std::int64_t()>; // microseconds since the Unix epoch

    FlowEngine(const study::Study& study, storage::Writer& writer, Clock clock = {});
    // clicker simulate --seed: new participants' ids, tokens and seeds from
    // `ids` (which must outlive the engine) instead of the system's source.
    void use_ids(session::IdSource& ids) { ids_ = &ids; }
    ~FlowEngine() override;
    FlowEngine(const FlowEngine&) = delete;
    FlowEngine& operator=(const FlowEngine&) = delete;

    // Reads every participant of this study (before serving; blocking is fine then).
    void restore(SQLite::Database& db);

    // Start or resume from the landing query; `cookie_token` is the page's cookie, if any.
    void start(const std::map<std::string, std::string>& query, const std::string& cookie_token, ReplyFn reply);
    // The participant's current view (401 for an unknown token).
    [[nodiscard]] Reply view(const std::string& token);
    // Submit the result of phase `index` (idempotent per phase and attempt).
    void submit(const std::string& token, int index, const nlohmann::json& body, ReplyFn reply);

    // TrainingGateway.
    std::optional<TrainingAssignment> current_training(std::string_view participant_token) override;
    void training_finished(const TrainingAssignment& assignment, const TrainingOutcome& outcome,
                           std::function<void(bool ok)> done) override;

    // Participants counted per cell (completed + active, after releasing timed-out ones).
    [[nodiscard]] std::vector<int> cell_fill();
    [[nodiscard]] std::size_t participant_count();

private:
    nlohmann::json view_of(const Participant& p) const;
    nlohmann::json phase_view(const Participant& p, const study::ResolvedPhase& phase) const;
    nlohmann::json outcome_view(const Participant& p, const std::string& outcome) const;
    nlohmann::json text(const std::string& file, const Participant& p) const;
    const study::ResolvedPhase* current_phase(const Participant& p) const;
    void release_timed_out(std::vector<std::function<void(SQLite::Database&)>>& writes);
    void advance(Participant& p, const std::string& outcome, std::vector<std::function<void(SQLite::Database&)>>& writes);
    nlohmann::json evaluate_bonuses(const Participant& p) const;
    std::vector<int> fill_locked() const;
    void commit(std::vector<std::function<void(SQLite::Database&)>> writes, std::function<void(bool)> done);

    const study::Study& study_;
    storage::Writer& writer_;
    Clock clock_;
    session::IdSource* ids_ = &session::IdSource::system();
    std::mutex mutex_;
    std::map<std::string, std::shared_ptr<Participant>> by_token_;
    std::map<std::string, std::shared_ptr<Participant>> by_id_;
    std::map<std::string, std::shared_ptr<Participant>> by_external_;     // "source\nexternal id"
};

} // namespace clicker::flow
