#pragma once
// One participant's training block: the step loop (choose an action, compute
// its entropy H in the state where it is chosen, T from the speed model,
// apply, send, collect feedback for T, credit the window's last press,
// update the learner), its timing record, pauses, stop rules and resume.
//
// Everything runs serialised on the injected Scheduler (a strand in clicker
// serve, virtual time in clicker simulate); the session never reads the
// system clock. Its state is a pure function of its block, seed and stored
// steps, so start() rebuilds a session that was interrupted (a restart, a
// kill -9) by replaying its committed training_steps rows. Feedback is
// acknowledged only after its row committed; resent presses are deduplicated
// by (session, client seq).
//
// The public methods may be called from any thread: they post to the scheduler.

#include "server/flow/training_gateway.hpp"
#include "server/protocol/client_message.hpp"
#include "server/session/clock.hpp"
#include "server/session/feedback_window.hpp"
#include "server/session/peer.hpp"
#include "server/session/scheduler.hpp"
#include "server/session/session_store.hpp"
#include "server/session/step_clock.hpp"
#include "server/session/tutorial_script.hpp"
#include "server/training/block_spec.hpp"
#include "learner/cleanup/layout_json.hpp"
#include "learner/planning/environment_plans.hpp"
#include "server/training/agent.hpp"

#include <nlohmann/json.hpp>

#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <tuple>
#include <vector>

namespace SQLite {
class Database;
}
namespace clicker::auth {
class IdSource;
}
namespace clicker::storage {
class Writer;
}
namespace clicker::study {
struct StudyResources;
}
namespace clicker::training {
class PlanCache;
}

namespace clicker::session {

namespace rows {
struct StoredSession;
}
class LatenessHistogram;
class SessionRegistry;

struct SessionServices {
    storage::Writer* writer = nullptr;
    flow::TrainingGateway* gateway = nullptr;   // null: no study engine (tests, simulate)
    training::PlanCache* plans = nullptr;
    const study::StudyResources* resources = nullptr;
    SessionRegistry* registry = nullptr;        // null: not registered
    LatenessHistogram* lateness = nullptr;      // null: not measured
    auth::IdSource* ids = nullptr;              // null: the system's random source
    // clicker serve: ordered writes, retried until stored (SessionStore);
    // clicker simulate and most unit tests: rows straight to the writer.
    SessionStore::Mode write_mode = SessionStore::Mode::direct;
    std::atomic<std::int64_t>* rows_waiting = nullptr; // rows held back for a retry, process-wide
};

// What a test or clicker simulate may read about a session (on its scheduler's thread).
struct SessionSnapshot {
    std::string session_id;
    std::int64_t completed_steps = 0;
    bool ended = false;
    std::string stop_reason;
    bool passed = false;
    nlohmann::json beliefs;                    // the agent's beliefs() (P(t | F) by task for goal_sabl), or null
    nlohmann::json learner_state;              // the agent's learner_state(): everything its choices depend on
    std::vector<std::string> actions;          // every completed step's action
    std::vector<int> credited;                 // every completed step's credited value
};

class TrainingSession : public std::enable_shared_from_this<TrainingSession> {
public:
    TrainingSession(SessionServices services, flow::TrainingAssignment assignment,
                    std::shared_ptr<Scheduler> scheduler);

    [[nodiscard]] static std::string key_of(const flow::TrainingAssignment& a);

    // Loads any stored rows of this block (rebuilding the session from them)
    // or creates its row, then prepares the learner (plans on the pool).
    void start();
    // A connection arrives (first time, reconnect or reload): the session
    // sends a welcome and steps while it is attached.
    void attach(std::shared_ptr<Peer> peer);
    // The connection is gone: the open window pauses and the grace period runs.
    void detach(const Peer* peer);
    // One protocol message from the attached peer.
    void receive(const Peer* peer, std::string text);
    // The participant withdrew (FlowEngine::withdraw): the block stops where
    // it is, the page is closed with close_code::withdrawn, rows not yet
    // stored are dropped, and `then` runs (on the scheduler) once no write of
    // this session is left in the writer's queue.
    void withdraw(std::function<void()> then);

    [[nodiscard]] Scheduler& scheduler() { return *scheduler_; }
    // Only on the scheduler's thread.
    [[nodiscard]] SessionSnapshot snapshot() const;

    // Where the step loop is. Pauses (a hidden tab, lost focus, a dropped
    // connection) stop the open window's clock without leaving `stepping`.
    enum class State {
        loading,  // reading stored rows and planning; messages are not taken yet
        idle,     // ready, no window open: waiting for a page or for it to show again
        stepping, // a step's feedback window is open
        ending,   // the outcome is being stored; input is kept but not credited
        ended,    // the outcome is stored (or was, before a rebuild)
        failed,   // the block cannot run; connections are closed with cannot_run
        withdrawn, // the participant withdrew: nothing more is stored; connections are closed with withdrawn
    };
    [[nodiscard]] static std::string_view state_name(State state);
    // The table of allowed moves (training_session.cpp).
    [[nodiscard]] static bool can_move(State from, State to);

private:
    // An action suggestion, as it is kept for the step it is credited to.
    struct Suggestion {
        std::int64_t seq = 0;
        learner::ActionId action = 0;
    };
    struct OpenStep {
        std::int64_t index = 0;
        std::string state_before;
        std::string action;
        nlohmann::json state_after;
        double entropy = 0;
        std::size_t num_applicable = 0;
        nlohmann::json top;
        double interval_ms = 0;
        std::int64_t window_us = 0;       // the feedback window: T, or less where the time limit cuts it
        std::int64_t scheduled_us = 0;
        std::int64_t sent_us = 0;
        std::optional<bool> optimal;      // the action, for the target task
        std::optional<int> credited;      // set when the step is taken (action input), else at the close
        bool held = false;                // a tutorial prompt holds the window for a press
    };

    void enter(State next);
    [[nodiscard]] bool over() const
    {
        return state_ == State::ended || state_ == State::failed || state_ == State::withdrawn;
    }
    [[nodiscard]] bool taking_input() const
    {
        return state_ != State::ending && state_ != State::ended && state_ != State::failed &&
               state_ != State::withdrawn;
    }
    void on_loaded(std::shared_ptr<rows::StoredSession> stored);
    void on_plans(std::shared_ptr<const learner::planning::EnvironmentPlans> plans, const std::string& error);
    void fail(const std::string& why);
    void send_welcome();
    void maybe_begin();
    void begin_step(SteadyTime scheduled);
    // Closes the open window: credits it, stores the step, and (Next::go)
    // applies the stop rules and begins the next step.
    enum class Next { go, stop };
    void close_step(Next next = Next::go);
    void pause_window(const std::string& reason);
    void resume_window();
    void end(const std::string& reason, bool passed);
    // Tells the flow how the block ended (try `tries` of max_end_reports),
    // then finish_end: "ended" to the page, out of the registry.
    void report_end(const flow::TrainingOutcome& outcome, int tries);
    void finish_end(bool ok);
    static constexpr int max_end_reports = 5;
    static constexpr std::chrono::milliseconds end_report_retry{1000};
    void send_ping();
    void on_feedback(const protocol::FeedbackMessage& m, std::int64_t received_us);
    void on_suggest(const protocol::SuggestMessage& m, std::int64_t received_us);
    // "Finish training": refused (and recorded) before the block's minimum.
    void on_finish(const protocol::FinishMessage& m, std::int64_t received_us);
    // Whether Finish is allowed once `shown` steps were shown (stop.finish_after).
    [[nodiscard]] bool finish_available(std::int64_t shown) const;
    [[nodiscard]] std::int64_t steps_shown() const { return state_ == State::stepping ? open_.index + 1 : completed_; }
    // A tutorial prompt for the page: its id, what it asks and its words.
    [[nodiscard]] static nlohmann::json prompt_json(const training::TutorialPrompt& p);
    // A tutorial prompt ended: tell the page what was right, store how it ended.
    void prompt_ended(const PromptEnd& e);
    // A tutorial prompt starts with step `index`: store it.
    void prompt_shown(const training::TutorialPrompt& p, std::int64_t index);
    // A client event seen before (or after the end): ack it once its row committed.
    void ack_after_queue(std::int64_t seq);
    // An input that came after the block stopped taking input: kept in
    // training_inputs_after_end, not credited, acknowledged once stored if
    // the connection is still open (the "ended" message closes it).
    struct LateInput {
        std::int64_t seq = 0;
        std::int64_t shown_step = 0;
        std::optional<int> value;          // feedback
        std::optional<std::string> action; // suggestion
        protocol::InputDevice input = protocol::InputDevice::button;
        double client_time_ms = 0.0;
        std::int64_t received_us = 0;
    };
    void keep_after_end(const LateInput& in);
    // Takes the next action: the pending one (action input) or a new choice.
    training::Choice take_choice();
    // Action input: credits step `index` (the last applied action) with its
    // last suggestion and chooses the next action. Returns Omega.
    int credit_suggestion(std::int64_t index);
    // The window of a step with interval T: T, or what is left of the time limit.
    [[nodiscard]] std::int64_t window_of(std::int64_t interval_us) const;
    [[nodiscard]] bool action_input() const { return spec_->input == training::InputMode::action; }
    void on_pong(const protocol::PongMessage& m, std::int64_t received_us);
    void on_rendered(const protocol::RenderedMessage& m, std::int64_t received_us);
    void send(const std::string& text);
    // A row of record: nothing waits for it (storage::WriteJob::awaited).
    void store(std::function<void(SQLite::Database&)> apply);
    // A write something waits for: `then` runs on the scheduler after it.
    void store(std::function<void(SQLite::Database&)> apply, std::function<void(bool ok)> then);
    // Whether the next step may begin as far as storage goes: writes succeed
    // and fewer than max_unstored_steps closed steps wait for their rows.
    [[nodiscard]] bool can_store() const;
    // The store started retrying (true) or caught up (false).
    void on_storage(bool failing);
    void on_step_stored();
    [[nodiscard]] std::int64_t now_us() const { return timeline_.to_us(scheduler_->now()); }
    // A timer handler that does not own the session: a pending timer must
    // never keep a dropped session (and its plans) alive, so it holds a weak
    // reference and does nothing once the session is gone.
    template <class F> [[nodiscard]] std::function<void()> weakly(F f)
    {
        return [weak = weak_from_this(), f = std::move(f)] {
            if (const auto self = weak.lock()) {
                f(*self);
            }
        };
    }

    SessionServices services_;
    flow::TrainingAssignment assignment_; // its block: the one this session runs (the stored one after a rebuild)
    std::shared_ptr<Scheduler> scheduler_;
    TimeLine timeline_;
    std::string key_;
    std::unique_ptr<Timer> step_timer_;
    std::unique_ptr<Timer> grace_timer_;
    std::unique_ptr<Timer> ping_timer_;

    std::string id_;
    std::uint64_t seed_ = 0;
    std::optional<training::BlockSpec> spec_;
    const learner::cleanup::Environment* environment_ = nullptr;
    std::unique_ptr<training::Agent> agent_;
    std::optional<training::Choice> pending_; // action input: the next action, chosen when the previous step was taken
    std::optional<TutorialScript> tutorial_;  // a block with tutorial prompts
    std::shared_ptr<Peer> peer_;

    std::shared_ptr<SessionStore> store_;
    std::int64_t unstored_steps_ = 0; // closed steps whose rows are not stored yet (ordered writes)
    State state_ = State::loading;
    bool rebuilt_ = false;     // the block ran before: rebuilt from its stored rows
    bool page_paused_ = false; // the page said it is hidden or lost focus
    std::string stop_reason_;
    bool passed_ = false;
    std::string pause_reason_;
    std::int64_t pause_started_us_ = 0;

    StepClock clock_;
    FeedbackWindow window_;
    OpenStep open_;
    std::int64_t completed_ = 0;
    std::int64_t active_us_ = 0;          // sum of completed windows (unpaused), what the time limit counts
    std::optional<std::int64_t> goal_step_;
    std::vector<std::string> actions_;
    std::vector<int> credited_;
    std::map<std::int64_t, std::vector<Press>> carried_; // stored presses for windows not yet closed
    std::map<std::int64_t, std::vector<Suggestion>> suggestions_; // by credited step, in arrival order, until taken
    std::set<std::int64_t> seen_seqs_;
    std::int64_t presses_ = 0;
    std::int64_t next_ping_id_ = 0;
    std::map<std::int64_t, std::int64_t> pings_; // id -> sent_us
    std::optional<std::pair<std::int64_t, double>> best_clock_; // (rtt_us, offset_ms) with the lowest RTT
};

} // namespace clicker::session
