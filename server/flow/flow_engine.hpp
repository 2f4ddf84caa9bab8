#pragma once
// The participant flow at run time: every participant's state lives here in
// memory (one mutex; each operation is short and never touches the disk) and
// is persisted through the Writer. Answers reach the caller only after the
// transaction committed. `restore` rebuilds the registry from SQLite at
// start-up, so a restart loses nothing.
//
// Views (what GET /api/flow answers) are JSON; docs/PARTICIPANT_API.md.

#include "server/auth/id_source.hpp"
#include "server/flow/participant_registry.hpp"
#include "server/flow/participant_rows.hpp"
#include "server/flow/start_limiter.hpp"
#include "server/flow/training_gateway.hpp"
#include "server/participants/identity.hpp"
#include "server/study/flow_resolver.hpp"
#include "server/study/params_pool.hpp"
#include "server/study/phase_kind.hpp"
#include "server/study/study.hpp"
#include "server/withdrawal/withdrawal_request.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <set>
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

// What the engine allows from outside (clicker serve options).
struct FlowLimits {
    StartLimits starts;                 // new participants per address
    std::size_t max_unconsented = 20'000; // held at once before consent (each is a row and memory)
};

class FlowEngine final : public TrainingGateway {
public:
    using Clock = std::function<std::int64_t()>; // microseconds since the Unix epoch

    FlowEngine(const study::Study& study, storage::Writer& writer, Clock clock = {}, FlowLimits limits = {});
    // clicker simulate --seed: new participants' ids, tokens and seeds from
    // `ids` (which must outlive the engine) instead of the system's source.
    void use_ids(auth::IdSource& ids) { ids_ = &ids; }
    // Told the id of each participant whose flow ends (completed, screened
    // out, excluded, declined, abandoned) or who is withdrawn, so that state
    // kept for their training elsewhere (the language gateway's dogs) goes
    // with them. Set before serving. It runs with the engine's lock held,
    // often on the writer thread, so it must not block or call the engine.
    using ParticipantDone = std::function<void(const std::string& participant_id)>;
    void on_participant_done(ParticipantDone done) { participant_done_ = std::move(done); }
    ~FlowEngine() override;
    FlowEngine(const FlowEngine&) = delete;
    FlowEngine& operator=(const FlowEngine&) = delete;

    // Before serving (blocking is fine then): reads the participants in
    // progress and the cells' fill; the rest is read when a request names
    // them, so start-up does not grow with finished or abandoned participants.
    // Cookies an older database stored as such are replaced by their digests.
    void restore(SQLite::Database& db);

    // Start or resume from the landing query; `cookie_token` is the page's
    // cookie, if any; `client` the address new participants are counted against.
    void start(const std::map<std::string, std::string>& query, const std::string& cookie_token,
               const std::string& client, ReplyFn reply);
    // The participant's current view (401 for an unknown token).
    void view(const std::string& token, ReplyFn reply);
    // Submit the result of phase `index` (idempotent per phase and attempt).
    void submit(const std::string& token, int index, const nlohmann::json& body, ReplyFn reply);

    // TrainingGateway. A participant in training is always in memory.
    std::optional<TrainingAssignment> current_training(std::string_view participant_token) override;
    void training_finished(const TrainingAssignment& assignment, const TrainingOutcome& outcome,
                           std::function<void(bool ok)> done) override;

    // Withdrawal (flow_withdrawal.cpp): finds the participant, forgets them
    // here (so no request reaches them again), has `end_live` stop their
    // live training session, and then deletes every row of theirs
    // (withdrawal/participant_erasure.hpp). `end_live` calls its `then` once
    // the session writes nothing more. Replies 200 {"withdrawn", "study",
    // "rows_deleted"}, 404 for nobody, 503 when the delete failed (nothing
    // was deleted then; try again).
    using EndLiveTraining = std::function<void(const std::string& participant_id, std::function<void()> then)>;
    void withdraw(withdrawal::WithdrawalRequest request, std::string withdrawn_by, EndLiveTraining end_live,
                  ReplyFn reply);
    // Deletes the panel ids of `request` (withdrawal/panel_id_unlinking.hpp),
    // and from the participants in memory. 200 {"removed", "unfinished"}, or
    // 409 when it refused (unfinished participations and no force).
    void unlink_ids(withdrawal::UnlinkRequest request, ReplyFn reply);

    // A signed-in researcher's preview of `cell` (0-based): a new participant
    // on the real pages from consent on, always in that cell, flagged
    // preview, never counted in the fill. The reply carries the cookie token
    // like a start's; 400 for a cell the study does not have.
    void start_preview(int cell, ReplyFn reply);

    // Participants counted per cell (completed + active, after releasing timed-out ones).
    [[nodiscard]] std::vector<int> cell_fill();
    // Participants held in memory now (the rest are only in the database).
    [[nodiscard]] std::size_t participants_in_memory();

private:
    using Lock = std::unique_lock<std::mutex>;
    nlohmann::json view_of(const Participant& p) const;
    nlohmann::json phase_view(const Participant& p, const study::ResolvedPhase& phase) const;
    nlohmann::json outcome_view(const Participant& p, const std::string& outcome) const;
    // The outcome page a finished participant sees: their status, except
    // "requirements_not_met" for those screened out by the device check.
    std::string outcome_name(const Participant& p) const;
    nlohmann::json refusal_view(const Participant& p, const std::string& outcome) const;
    const study::PhaseKind& kind_of(const study::ResolvedPhase& phase) const;
    const study::ResolvedPhase* current_phase(const Participant& p) const;
    void release_timed_out(rows::Writes& writes);
    void evict_idle_unconsented();
    void advance(Participant& p, study::PhaseOutcome outcome, rows::Writes& writes);
    // Replaces *p with `next` and updates the indices and the cells' fill.
    void replace(Participant& p, Participant next);
    void count_in_fill(const Participant& p, int delta);
    void commit(rows::Writes writes, std::function<void(bool)> done);
    void resolve(Participant& p);
    // Reads the participants `lookup` names into memory (on the writer
    // thread, in order with the writes), then calls `then` without the lock.
    void load(rows::Lookup lookup, std::function<void()> then);
    void start_loaded(const std::map<std::string, std::string>& query, const std::string& cookie_token,
                      const std::string& client, ReplyFn reply, Lock lock, bool start_paid);
    void resume(const std::shared_ptr<Participant>& p, bool new_browser, ReplyFn reply);
    // `start_paid`: the address's start was taken already (to read the id from the database).
    void create(const participants::Identity& id, const std::string& client, ReplyFn reply, Lock lock,
                bool start_paid, int preview_cell = -1);
    // The steps of withdraw after the lookup (flow_withdrawal.cpp).
    void forget_and_stop(withdrawal::Found who, std::string reason, std::string by, const EndLiveTraining& end_live,
                         ReplyFn reply);
    void erase_withdrawn(withdrawal::Found who, std::shared_ptr<Participant> held, std::string reason, std::string by,
                         ReplyFn reply);
    void submit_loaded(const std::shared_ptr<Participant>& p, int index, const nlohmann::json& body, ReplyFn reply,
                       Lock lock);

    const study::Study& study_;
    storage::Writer& writer_;
    Clock clock_;
    FlowLimits limits_;
    auth::IdSource* ids_ = &auth::IdSource::system();
    ParticipantDone participant_done_;
    std::mutex mutex_;
    ParticipantRegistry registry_;
    StartLimiter starts_;
    std::vector<int> fill_; // per cell: completed + active participants, in memory or not
    std::set<std::string> withdrawn_; // ids being withdrawn (flow_withdrawal.cpp): not loaded, not counted
    // Starts waiting for a read of the same people already under way (keyed
    // by what is read): one read, paid for once, for concurrent starts of one
    // panel id or cookie.
    std::map<std::string, std::vector<std::function<void()>>> pending_reads_;
    study::ParamsPool params_pool_;   // the flows' phase definitions, one copy each
};

} // namespace clicker::flow
