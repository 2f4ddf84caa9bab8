#include "server/session/training_session.hpp"

#include "server/auth/id_source.hpp"
#include "server/protocol/server_message.hpp"
#include "server/session/lateness_histogram.hpp"
#include "server/session/session_registry.hpp"
#include "server/session/session_rows.hpp"
#include "server/storage/writer.hpp"
#include "server/study/rich_text.hpp"
#include "server/study/study_resources.hpp"
#include "server/training/make_agent.hpp"
#include "server/training/plan_cache.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <array>
#include <numeric>

namespace clicker::session {

namespace {

using nlohmann::json;

constexpr auto ping_every = std::chrono::seconds(2);
constexpr std::size_t top_actions = 3;
constexpr std::size_t pings_kept = 16;
// How many closed steps may wait for their rows to be stored before the
// block waits too ("saving"): so a server killed at any moment loses at most
// this many steps, and a page is at most this many ahead of the session
// rebuilt from what was stored (see on_feedback).
constexpr std::int64_t max_unstored_steps = 2;

ClockSource clock_of(const std::shared_ptr<Scheduler>& s)
{
    return ClockSource{[s] { return s->now(); }, [s] { return s->wall_now_us(); }};
}

json top_probabilities(const Eigen::VectorXd& p, const training::Agent& agent)
{
    std::vector<std::size_t> order(static_cast<std::size_t>(p.size()));
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return p[static_cast<Eigen::Index>(a)] > p[static_cast<Eigen::Index>(b)]; });
    json out = json::array();
    for (std::size_t i = 0; i < std::min(top_actions, order.size()); ++i) {
        const double v = p[static_cast<Eigen::Index>(order[i])];
        if (v <= 0.0) {
            break;
        }
        out.push_back({agent.action_name(order[i]), v});
    }
    return out;
}

constexpr const char* withdrawn_message = "You have withdrawn from this study, and your data have been deleted.";

// Which moves of the step loop are allowed (rows: from, columns: to; the
// order of TrainingSession::State).
constexpr std::array<std::array<bool, 7>, 7> allowed{{
    //              loading idle   stepping ending ended  failed withdrawn
    /* loading   */ {false, true,  false,   true,  false, true,  true},
    /* idle      */ {false, false, true,    true,  false, true,  true},
    /* stepping  */ {false, true,  false,   true,  false, true,  true},
    /* ending    */ {false, false, false,   false, true,  true,  true},
    /* ended     */ {false, false, false,   false, false, false, true},
    /* failed    */ {false, false, false,   false, false, false, true},
    /* withdrawn */ {false, false, false,   false, false, false, false},
}};

} // namespace

std::string_view TrainingSession::state_name(State state)
{
    switch (state) {
    case State::loading: return "loading";
    case State::idle: return "idle";
    case State::stepping: return "stepping";
    case State::ending: return "ending";
    case State::ended: return "ended";
    case State::failed: return "failed";
    case State::withdrawn: return "withdrawn";
    }
    return "?";
}

bool TrainingSession::can_move(State from, State to)
{
    return allowed[static_cast<std::size_t>(from)][static_cast<std::size_t>(to)];
}

void TrainingSession::enter(State next)
{
    if (!can_move(state_, next)) {
        // A bug, never input: say so loudly, and move anyway so the session
        // cannot hang in a state it should have left.
        spdlog::critical("training session {}: {} -> {} is not an allowed move", id_, state_name(state_),
                         state_name(next));
    }
    state_ = next;
}

TrainingSession::TrainingSession(SessionServices services, flow::TrainingAssignment assignment,
                                 std::shared_ptr<Scheduler> scheduler)
    : services_(services), assignment_(std::move(assignment)), scheduler_(std::move(scheduler)),
      timeline_(clock_of(scheduler_)), key_(key_of(assignment_)), step_timer_(scheduler_->make_timer()),
      grace_timer_(scheduler_->make_timer()), ping_timer_(scheduler_->make_timer()),
      store_(std::make_shared<SessionStore>(services_.writer, scheduler_, services_.write_mode, key_,
                                            services_.rows_waiting))
{
}

std::string TrainingSession::key_of(const flow::TrainingAssignment& a)
{
    return a.participant_id + "/" + std::to_string(a.phase_index) + "/" + std::to_string(a.attempt);
}

SessionSnapshot TrainingSession::snapshot() const
{
    SessionSnapshot s;
    s.session_id = id_;
    s.completed_steps = completed_;
    s.ended = over();
    s.stop_reason = stop_reason_;
    s.passed = passed_;
    s.beliefs = agent_ ? agent_->beliefs() : json(nullptr);
    s.learner_state = agent_ ? agent_->learner_state() : json(nullptr);
    s.actions = actions_;
    s.credited = credited_;
    return s;
}

// ---- loading and rebuilding --------------------------------------------------------------

void TrainingSession::start()
{
    store_->on_trouble([weak = weak_from_this()](bool failing) {
        if (const auto self = weak.lock()) {
            self->on_storage(failing);
        }
    });
    auto stored = std::make_shared<rows::StoredSession>();
    next_ping_id_ = timeline_.to_us(scheduler_->now());
    store([stored, a = assignment_](SQLite::Database& db) { *stored = rows::read_session(db, a); },
          [self = shared_from_this(), stored](bool ok) {
              if (!ok) {
                  return self->fail("the stored session could not be read");
              }
              self->on_loaded(stored);
          });
}

void TrainingSession::on_loaded(std::shared_ptr<rows::StoredSession> stored)
{
    if (state_ == State::withdrawn) {
        return;
    }
    if (stored->found) {
        id_ = stored->session_id;
        seed_ = stored->seed;
        // The stored block is the one the session ran: a rebuild uses it, not
        // whatever the study says now (and the outcome report carries it).
        assignment_.block = json::parse(stored->block, nullptr, false);
        rebuilt_ = true;
        stop_reason_ = stored->stop_reason;
        passed_ = stored->passed;
    } else {
        id_ = (services_.ids ? *services_.ids : auth::IdSource::system()).uuid();
        seed_ = assignment_.seed;
    }
    auto parsed = training::parse_block(assignment_.block, "/block");
    if (!parsed.spec) {
        return fail("the block is not valid: " + (parsed.errors.empty() ? std::string("?") : parsed.errors[0].path + ": " +
                                                                                              parsed.errors[0].message));
    }
    spec_ = std::move(parsed.spec);
    if (!spec_->tutorial_prompts.empty()) {
        tutorial_.emplace(spec_->tutorial_prompts);
    }
    if (spec_->domain == training::Domain::cleanup) {
        environment_ = services_.resources ? services_.resources->environment(spec_->environment) : nullptr;
        if (!environment_) {
            return fail("the study has no environment called " + spec_->environment);
        }
    }
    if (stored->ended) {
        // Nothing to rebuild, but the end and the flow's advance are two
        // commits: a crash between them left the flow on this block. Report
        // the end again (the flow records it once), then a reconnect only
        // hears how the block ended.
        enter(State::ending);
        const json summary = json::parse(stored->summary, nullptr, false);
        return report_end({stop_reason_, passed_, summary.is_discarded() ? json::object() : summary}, 0);
    }
    if (!stored->found) {
        store([row = rows::NewSession{id_, assignment_, assignment_.block.dump(), seed_, now_us()}](SQLite::Database& db) {
            rows::insert(db, row);
        });
    }
    // What the rebuild replays.
    for (const auto& [credited_step, press] : stored->feedback) {
        seen_seqs_.insert(press.seq);
        ++presses_;
        if (credited_step >= static_cast<std::int64_t>(stored->steps.size())) {
            carried_[credited_step].push_back(press);
        }
    }
    for (const auto& sg : stored->suggestions) {
        seen_seqs_.insert(std::get<1>(sg));
        ++presses_;
    }
    seen_seqs_.insert(stored->finish_seqs.begin(), stored->finish_seqs.end());
    auto steps = std::make_shared<std::vector<rows::StoredStep>>(std::move(stored->steps));
    auto suggestions = std::make_shared<decltype(stored->suggestions)>(std::move(stored->suggestions));
    auto replay = [self = shared_from_this(), steps, suggestions](
                      std::shared_ptr<const learner::planning::EnvironmentPlans> plans, const std::string& error) {
        if (self->state_ == State::withdrawn) {
            return; // withdrawn while planning
        }
        self->on_plans(std::move(plans), error);
        if (!self->agent_) {
            return;
        }
        for (const auto& [credited_step, seq, name] : *suggestions) {
            if (const auto a = self->agent_->suggestible_action(name)) {
                self->suggestions_[credited_step].push_back({seq, *a});
            }
        }
        // The same calls, in the same order, as the live steps made.
        for (const auto& s : *steps) {
            const auto choice = self->take_choice();
            const std::string name = self->agent_->action_name(choice.action);
            if (name != s.action || s.index != self->completed_) {
                return self->fail("the stored steps do not replay (step " + std::to_string(s.index) + ": stored " +
                                  s.action + ", replayed " + name + ")");
            }
            const std::int64_t window = self->window_of(std::llround(s.interval_ms * 1000.0));
            // A tutorial's prompts follow the same steps again (no rows: they are stored).
            const std::string before = self->tutorial_ ? self->agent_->state_key() : std::string();
            const std::optional<bool> optimal = self->tutorial_ ? self->agent_->optimal(choice.action) : std::nullopt;
            self->agent_->apply(choice.action);
            if (self->tutorial_) {
                self->tutorial_->step_taken(
                    {s.index, self->agent_->state_key() != before, optimal, self->agent_->at_target_goal()});
            }
            if (self->action_input()) {
                const int omega = self->credit_suggestion(s.index);
                if (omega != s.credited) {
                    return self->fail("the stored suggestions do not replay (step " + std::to_string(s.index) + ")");
                }
            } else {
                self->agent_->credit(static_cast<learner::Feedback>(s.credited));
            }
            if (self->tutorial_) {
                self->tutorial_->window_closed(s.index, s.credited);
            }
            if (!self->goal_step_ && self->agent_->at_target_goal()) {
                self->goal_step_ = s.index;
            }
            self->actions_.push_back(name);
            self->credited_.push_back(s.credited);
            self->active_us_ += window;
            ++self->completed_;
        }
        self->enter(State::idle);
        if (self->peer_) {
            self->send_welcome();
        }
        self->maybe_begin();
    };
    if (spec_->learner.kind == training::LearnerKind::goal_sabl) {
        if (!services_.plans) {
            return fail("no planner is available");
        }
        // Planning runs on the pool; virtual time waits for it.
        const auto hold = scheduler_->hold();
        services_.plans->get(*environment_, environment_->task_hypotheses,
                             [self = shared_from_this(), replay, hold](auto plans, std::string error) mutable {
                                 // Hand the session over to the scheduler: the pool thread keeps no
                                 // reference, so it never runs the session's destructor.
                                 auto scheduler = self->scheduler_;
                                 scheduler->post_held(hold, [self = std::move(self), replay, plans, error] {
                                     replay(plans, error);
                                 });
                             });
    } else {
        replay(nullptr, "");
    }
}

void TrainingSession::on_plans(std::shared_ptr<const learner::planning::EnvironmentPlans> plans,
                               const std::string& error)
{
    if (!error.empty()) {
        return fail("planning failed: " + error);
    }
    try {
        std::shared_ptr<learner::burlap2015::PlanMemo> memo;
        if (environment_ && services_.plans && spec_->learner.policy == training::PolicyMode::burlap_2015) {
            memo = services_.plans->burlap_memo(*environment_);
        }
        agent_ = training::make_agent(*spec_, environment_, std::move(plans), seed_, std::move(memo));
    } catch (const std::exception& e) {
        fail(std::string("the learner could not be built: ") + e.what());
    }
}

void TrainingSession::withdraw(std::function<void()> then)
{
    scheduler_->post([self = shared_from_this(), then = std::move(then)]() mutable {
        self->enter(State::withdrawn);
        self->step_timer_->cancel();
        self->grace_timer_->cancel();
        self->ping_timer_->cancel();
        if (self->peer_) {
            self->peer_->close(close_code::withdrawn, withdrawn_message);
            self->peer_.reset();
        }
        if (self->services_.registry) {
            self->services_.registry->remove(self->key_, self.get());
        }
        // Rows not stored yet are the withdrawn participant's: dropped, not retried.
        self->store_->abandon(std::move(then));
    });
}

void TrainingSession::fail(const std::string& why)
{
    if (state_ == State::withdrawn) {
        return;
    }
    spdlog::error("training session {} ({}): {}", id_, key_, why);
    enter(State::failed);
    step_timer_->cancel();
    ping_timer_->cancel();
    if (peer_) {
        peer_->close(close_code::cannot_run, "This training block cannot run; please contact the researchers.");
        peer_.reset();
    }
    if (services_.registry) {
        services_.registry->remove(key_, this);
    }
}

// ---- connections -------------------------------------------------------------------------

void TrainingSession::attach(std::shared_ptr<Peer> peer)
{
    scheduler_->post([self = shared_from_this(), peer = std::move(peer)]() mutable {
        if (self->peer_ && self->peer_ != peer) {
            self->peer_->close(close_code::replaced, "This training session was opened in another tab or window.");
        }
        self->peer_ = std::move(peer);
        self->grace_timer_->cancel();
        self->page_paused_ = false; // a new page starts unpaused; it reports hidden/blur itself
        if (self->state_ == State::failed) {
            self->peer_->close(close_code::cannot_run, "This training block cannot run; please contact the researchers.");
            self->peer_.reset();
            return;
        }
        if (self->state_ == State::withdrawn) {
            self->peer_->close(close_code::withdrawn, withdrawn_message);
            self->peer_.reset();
            return;
        }
        if (self->state_ == State::ended) {
            self->send(protocol::encode("ended", {{"stop_reason", self->stop_reason_}, {"passed", self->passed_}}));
            self->peer_->close(close_code::ended, "the block has ended");
            self->peer_.reset();
            return;
        }
        if (self->state_ == State::loading || (self->state_ == State::ending && !self->agent_)) {
            // The welcome follows once the learner is ready; a rebuilt block
            // that had ended has no learner, and its "ended" follows the report.
            return;
        }
        self->send_welcome();
        if (self->store_->failing()) {
            self->send(protocol::encode("paused", {{"reason", "saving"}}));
        } else if (self->clock_.paused()) {
            self->resume_window();
        }
        self->maybe_begin();
    });
}

void TrainingSession::detach(const Peer* peer)
{
    scheduler_->post([self = shared_from_this(), peer] {
        if (self->peer_.get() != peer) {
            return;
        }
        self->peer_.reset();
        self->ping_timer_->cancel();
        if (self->over()) {
            return;
        }
        self->pause_window("disconnected");
        const auto grace = std::chrono::seconds(self->spec_ ? self->spec_->resume_grace_s : 120);
        self->grace_timer_->wait_until(self->scheduler_->now() + grace, self->weakly([](TrainingSession& me) {
            if (!me.peer_ && !me.over()) {
                me.end("abandoned", false);
            }
        }));
    });
}

void TrainingSession::receive(const Peer* peer, std::string text)
{
    scheduler_->post([self = shared_from_this(), peer, text = std::move(text)] {
        // Loading, or a rebuilt ended block reporting its end (no learner): nothing to take yet.
        if (self->peer_.get() != peer || self->state_ == State::loading ||
            (self->state_ == State::ending && !self->agent_)) {
            return;
        }
        const std::int64_t received = self->now_us();
        const protocol::ClientMessage message = protocol::parse_client_message(text);
        if (const auto* e = std::get_if<protocol::ParseError>(&message)) {
            self->send(protocol::error_message(e->reason));
        } else if (const auto* f = std::get_if<protocol::FeedbackMessage>(&message)) {
            self->on_feedback(*f, received);
        } else if (const auto* sg = std::get_if<protocol::SuggestMessage>(&message)) {
            self->on_suggest(*sg, received);
        } else if (const auto* r = std::get_if<protocol::RenderedMessage>(&message)) {
            self->on_rendered(*r, received);
        } else if (const auto* p = std::get_if<protocol::PongMessage>(&message)) {
            self->on_pong(*p, received);
        } else if (const auto* pause = std::get_if<protocol::PauseMessage>(&message)) {
            self->page_paused_ = true;
            self->pause_window(std::string(protocol::to_string(pause->reason)));
        } else if (std::holds_alternative<protocol::ResumeMessage>(message)) {
            self->page_paused_ = false;
            if (self->clock_.paused() && !self->store_->failing()) {
                self->resume_window();
            }
            self->maybe_begin();
        } else if (const auto* fin = std::get_if<protocol::FinishMessage>(&message)) {
            self->on_finish(*fin, received);
        }
    });
}

void TrainingSession::send_welcome()
{
    const auto& s = *spec_;
    json keys = {{"reward", s.keys.reward}, {"punish", s.keys.punish}};
    if (!s.keys.finish.empty()) {
        keys["finish"] = s.keys.finish;
    }
    json block = {{"domain", training::domain_name(s.domain)},
                  {"command", s.command.empty() && environment_ ? environment_->command : s.command},
                  {"keys", keys},
                  {"labels", s.labels},
                  {"finish_allowed", s.stop.finish_button},
                  {"input", s.input == training::InputMode::action ? "action" : "feedback"},
                  {"tutorial", tutorial_.has_value()}};
    if (s.stop.max_steps) {
        block["max_steps"] = *s.stop.max_steps;
    }
    if (s.stop.finish_button) {
        json after = json::object();
        if (s.stop.finish_after.steps > 0) {
            after["steps"] = s.stop.finish_after.steps;
        }
        if (s.stop.finish_after.seconds > 0) {
            after["seconds"] = s.stop.finish_after.seconds;
        }
        block["finish_after"] = after;
        block["finish_available"] = finish_available(steps_shown());
    }
    json environment = agent_->environment_json();
    if (s.domain == training::Domain::chase) {
        block["sprites"] = s.chase_sprites;
        environment["sprites"] = s.chase_sprites;
    }
    const bool stepping = state_ == State::stepping;
    const std::int64_t shown = stepping ? open_.index : completed_ - 1;
    const std::int64_t next_seq = seen_seqs_.empty() ? 0 : *seen_seqs_.rbegin() + 1;
    json welcome = {{"session_id", id_},
                    {"resumed", rebuilt_ || completed_ > 0 || stepping},
                    {"block", block},
                    {"environment", environment},
                    {"state", agent_->state_json()},
                    {"step", shown},
                    {"next_seq", next_seq}};
    // A page that (re)connects mid-tutorial sees the open prompt, or the last words said.
    if (tutorial_ && tutorial_->open()) {
        welcome["prompt"] = prompt_json(*tutorial_->open());
    } else if (tutorial_ && tutorial_->last_end()) {
        const auto& e = *tutorial_->last_end();
        const std::string& said = e.outcome == PromptOutcome::missed ? e.prompt->missed_text : e.prompt->done_text;
        welcome["prompt_said"] = {{"id", e.prompt->id}, {"outcome", prompt_outcome_name(e.outcome)},
                                  {"text", said.empty() ? json::array() : study::parse_rich_text(said)}};
    }
    send(protocol::encode("welcome", std::move(welcome)));
    send_ping();
}

// ---- the step loop -----------------------------------------------------------------------

void TrainingSession::maybe_begin()
{
    if (state_ == State::idle && peer_ && !page_paused_ && can_store()) {
        begin_step(scheduler_->now());
    }
}

void TrainingSession::begin_step(SteadyTime scheduled)
{
    const auto& s = *spec_;
    OpenStep step;
    step.index = completed_;
    step.state_before = agent_->state_key();
    // H is computed in the state where the action is chosen, before acting
    // (with action input, the action was chosen when the previous step was
    // taken, in this same state, after that step's update).
    const training::Choice choice = take_choice();
    step.entropy = choice.entropy;
    step.num_applicable = choice.num_applicable;
    step.top = top_probabilities(choice.distribution, *agent_);
    step.optimal = agent_->optimal(choice.action);
    const double seconds = s.speed.interval_seconds(choice.entropy);
    const auto interval = interval_duration(seconds);
    const std::int64_t interval_us = std::chrono::duration_cast<std::chrono::microseconds>(interval).count();
    step.interval_ms = static_cast<double>(interval_us) / 1000.0;
    step.window_us = window_of(interval_us);
    agent_->apply(choice.action);
    step.action = agent_->action_name(choice.action);
    const training::TutorialPrompt* prompt = nullptr;
    if (tutorial_) {
        prompt = tutorial_->step_taken(
            {step.index, agent_->state_key() != step.state_before, step.optimal, agent_->at_target_goal()});
        if (prompt && tutorial_->holds(step.index)) {
            // The agent waits for the asked press (the window closes soon after it).
            step.held = true;
            step.window_us = std::max<std::int64_t>(step.window_us, std::int64_t{prompt->wait_s} * 1'000'000);
        }
    }
    if (action_input()) {
        // The suggestions for this action were given while the previous
        // step was on screen (Raza's Algorithm 2): they are all in.
        step.credited = credit_suggestion(step.index);
    }
    json message = agent_->step_fields();
    step.state_after = message.contains("state") ? message["state"] : json(nullptr);
    message["index"] = step.index;
    message["action"] = step.action;
    if (prompt) {
        message["prompt"] = prompt_json(*prompt);
        prompt_shown(*prompt, step.index);
    }
    if (s.stop.finish_button) {
        message["finish_available"] = finish_available(step.index + 1);
    }
    clock_.start(scheduled, std::chrono::microseconds(step.window_us));
    window_.open(step.index);
    if (const auto it = carried_.find(step.index); it != carried_.end()) {
        for (const auto& p : it->second) {
            window_.add(p);
        }
        carried_.erase(it);
    }
    step.scheduled_us = timeline_.to_us(scheduled);
    step.sent_us = now_us();
    if (services_.lateness) {
        services_.lateness->add(step.sent_us - step.scheduled_us);
    }
    send(protocol::encode("step", std::move(message)));
    open_ = std::move(step);
    enter(State::stepping);
    step_timer_->wait_until(clock_.deadline(), weakly([](TrainingSession& me) { me.close_step(); }));
}

training::Choice TrainingSession::take_choice()
{
    if (pending_) {
        training::Choice c = std::move(*pending_);
        pending_.reset();
        return c;
    }
    return agent_->choose();
}

int TrainingSession::credit_suggestion(std::int64_t index)
{
    std::optional<learner::ActionId> suggested;
    if (const auto it = suggestions_.find(index); it != suggestions_.end()) {
        if (!it->second.empty()) {
            suggested = it->second.back().action; // the last one counts, as with presses
        }
        suggestions_.erase(it);
    }
    const int omega = agent_->suggest(suggested);
    pending_ = agent_->choose();
    return omega;
}

std::int64_t TrainingSession::window_of(std::int64_t interval_us) const
{
    if (!spec_->stop.time_limit_s) {
        return interval_us;
    }
    // The block ends at its time limit: the step that reaches it gets only
    // what is left (the presses inside still count for it).
    const auto limit_us = static_cast<std::int64_t>(std::llround(*spec_->stop.time_limit_s * 1e6));
    return std::max<std::int64_t>(1, std::min(interval_us, limit_us - active_us_));
}

void TrainingSession::close_step(Next next)
{
    if (state_ != State::stepping) {
        return;
    }
    enter(State::idle);
    step_timer_->cancel();
    int credited = 0;
    if (open_.credited) {
        credited = *open_.credited;
    } else {
        const learner::Feedback f = window_.credited();
        agent_->credit(f);
        credited = static_cast<int>(f);
    }
    const std::int64_t closed = now_us();
    const std::int64_t paused = std::chrono::duration_cast<std::chrono::microseconds>(clock_.paused_for()).count();
    if (open_.held) {
        open_.window_us = std::max<std::int64_t>(1, closed - open_.scheduled_us - paused); // as long as it waited
    }
    if (tutorial_) {
        if (const auto e = tutorial_->window_closed(open_.index, credited)) {
            prompt_ended(*e);
        }
    }
    const json beliefs = agent_->beliefs();
    rows::Step row{id_,
                   open_.index,
                   open_.state_before,
                   open_.action,
                   open_.state_after.dump(),
                   open_.entropy,
                   static_cast<std::int64_t>(open_.num_applicable),
                   open_.top.dump(),
                   open_.interval_ms,
                   open_.scheduled_us,
                   open_.sent_us,
                   closed,
                   paused,
                   credited,
                   beliefs.is_null() ? std::string() : beliefs.dump(),
                   open_.optimal};
    if (store_->mode() == SessionStore::Mode::ordered) {
        ++unstored_steps_;
        store([row = std::move(row)](SQLite::Database& db) { rows::insert(db, row); },
              [self = shared_from_this()](bool) {
                  --self->unstored_steps_;
                  self->on_step_stored();
              });
    } else {
        store([row = std::move(row)](SQLite::Database& db) { rows::insert(db, row); });
    }
    actions_.push_back(open_.action);
    credited_.push_back(credited);
    active_us_ += open_.window_us;
    ++completed_;
    if (!goal_step_ && agent_->at_target_goal()) {
        goal_step_ = open_.index;
    }
    if (next == Next::stop) {
        return;
    }
    const auto& stop = spec_->stop;
    if (spec_->verification) {
        if (goal_step_) {
            return end("verified", true);
        }
        if (completed_ >= spec_->verification->goal_within_steps) {
            return end("verification_failed", false);
        }
    }
    if (stop.learned && agent_->learned()) {
        return end("learned", true);
    }
    if (stop.max_steps && completed_ >= *stop.max_steps) {
        return end("step_limit", true);
    }
    if (stop.time_limit_s && active_us_ >= std::llround(*stop.time_limit_s * 1e6)) {
        return end("time_limit", true);
    }
    if (!peer_ || page_paused_) {
        return; // the next step waits for the page
    }
    if (!can_store()) {
        // The next step waits until the steps before it are stored.
        send(protocol::encode("paused", {{"reason", "saving"}}));
        return;
    }
    begin_step(clock_.deadline());
}

void TrainingSession::pause_window(const std::string& reason)
{
    if (state_ != State::stepping || clock_.paused()) {
        return;
    }
    // One reading serves both the step's clock and the pause row, so the
    // window's paused_us and the pause's duration_us are the same span.
    const SteadyTime now = scheduler_->now();
    clock_.pause(now);
    step_timer_->cancel();
    pause_reason_ = reason;
    pause_started_us_ = timeline_.to_us(now);
    send(protocol::encode("paused", {{"reason", reason}}));
}

void TrainingSession::resume_window()
{
    if (!clock_.paused()) {
        return;
    }
    const SteadyTime now = scheduler_->now();
    clock_.resume(now);
    const std::int64_t ended = timeline_.to_us(now);
    store([row = rows::Pause{id_, pause_started_us_, ended, pause_reason_, open_.index}](SQLite::Database& db) {
        rows::insert(db, row);
    });
    send(protocol::encode("resumed", json::object()));
    step_timer_->wait_until(clock_.deadline(), weakly([](TrainingSession& me) { me.close_step(); }));
}

void TrainingSession::end(const std::string& reason, bool passed)
{
    if (!taking_input()) {
        return;
    }
    enter(State::ending);
    step_timer_->cancel();
    grace_timer_->cancel();
    ping_timer_->cancel();
    stop_reason_ = reason;
    passed_ = passed;
    json summary = {{"session_id", id_},
                    {"stop_reason", reason},
                    {"steps", completed_},
                    {"presses", presses_},
                    {"active_ms", static_cast<double>(active_us_) / 1000.0},
                    {"goal_reached_step", goal_step_ ? json(*goal_step_) : json(nullptr)},
                    {"learned", agent_ && agent_->learned()},
                    {"beliefs", agent_ ? agent_->beliefs() : json(nullptr)}};
    if (agent_) {
        const json facts = agent_->facts(); // items() must not outlive its json
        for (const auto& [key, value] : facts.items()) {
            summary[key] = value;
        }
    }
    if (best_clock_) {
        summary["clock"] = {{"rtt_us", best_clock_->first}, {"offset_ms", best_clock_->second}};
    }
    flow::TrainingOutcome outcome{reason, passed, summary};
    store(
        [row = rows::SessionEnd{id_, now_us(), reason, passed, summary.dump()}](SQLite::Database& db) {
            rows::update(db, row);
        },
        [self = shared_from_this(), outcome](bool ok) {
            if (!ok) {
                return self->finish_end(false);
            }
            self->report_end(outcome, 0);
        });
}

void TrainingSession::report_end(const flow::TrainingOutcome& outcome, int tries)
{
    if (!services_.gateway) {
        return finish_end(true);
    }
    // The study engine records the outcome and advances the flow; the page
    // hears "ended" only after that committed too. Its answer comes from the
    // writer's completion (storage/writer.hpp), which virtual time already
    // waits for. A refusal is usually the participant's other commit in
    // flight (or a failed write): ask again a few times before giving up.
    services_.gateway->training_finished(assignment_, outcome, [self = shared_from_this(), outcome, tries](bool ok) {
        auto scheduler = self->scheduler_;
        scheduler->post([self, outcome, tries, ok] {
            if (self->state_ == State::withdrawn) {
                return; // withdrawn while the outcome was being stored: nothing more to say
            }
            if (ok || tries + 1 >= max_end_reports) {
                return self->finish_end(ok);
            }
            self->step_timer_->wait_until(self->scheduler_->now() + end_report_retry,
                                          [self, outcome, tries] { self->report_end(outcome, tries + 1); });
        });
    });
}

void TrainingSession::finish_end(bool ok)
{
    enter(State::ended);
    if (!ok) {
        spdlog::error("training session {}: the outcome was not stored", id_);
    }
    send(protocol::encode("ended", {{"stop_reason", stop_reason_}, {"passed", passed_}}));
    if (peer_) {
        peer_->close(close_code::ended, "the block has ended");
        peer_.reset();
    }
    if (services_.registry) {
        services_.registry->remove(key_, this);
    }
}

// ---- client events -----------------------------------------------------------------------

void TrainingSession::ack_after_queue(std::int64_t seq)
{
    // A resend (or a press after the end): its row, if any, is stored
    // already or queued ahead of this no-op, so ack once that committed.
    store([](SQLite::Database&) {}, [self = shared_from_this(), seq](bool ok) {
        if (ok) {
            self->send(protocol::ack_message(seq));
        }
    });
}

void TrainingSession::keep_after_end(const LateInput& in)
{
    seen_seqs_.insert(in.seq);
    store(
        [row = rows::LateInput{id_, in.seq, in.shown_step, in.value, in.action, std::string(protocol::to_string(in.input)),
                               in.client_time_ms, in.received_us}](SQLite::Database& db) { rows::insert(db, row); },
        [self = shared_from_this(), seq = in.seq](bool ok) {
            self->send(ok ? protocol::ack_message(seq)
                          : protocol::error_message("input " + std::to_string(seq) + " was not stored; resend it"));
        });
}

void TrainingSession::on_feedback(const protocol::FeedbackMessage& m, std::int64_t received_us)
{
    if (seen_seqs_.contains(m.seq)) {
        return ack_after_queue(m.seq);
    }
    if (!taking_input()) {
        return keep_after_end({m.seq, m.step, m.value, std::nullopt, m.input, m.client_time_ms, received_us});
    }
    if (action_input()) {
        send(protocol::error_message("this block takes action suggestions, not reward and punishment; feedback " +
                                     std::to_string(m.seq) + " was not counted"));
        return;
    }
    if (state_ != State::stepping) {
        send(protocol::error_message("no step is on screen yet; feedback " + std::to_string(m.seq) + " was not counted"));
        return;
    }
    // A server killed mid-block loses the rows of the steps still in flight,
    // so after a rebuild the page may have seen up to that many steps more
    // than the rebuilt session has taken again. Such a press waits for the
    // step it names (taken again the same way); anything further ahead is
    // not a step this block has shown.
    const std::int64_t lead = rebuilt_ ? max_unstored_steps : 0;
    if (m.step > open_.index + lead) {
        send(protocol::error_message("feedback names step " + std::to_string(m.step) + " but the last step shown is " +
                                     std::to_string(open_.index)));
        return;
    }
    Press p{m.seq, m.step, m.value, m.input, m.client_time_ms, received_us};
    const std::int64_t credited = std::max(open_.index, m.step);
    std::optional<bool> correct;
    if (credited == open_.index) {
        window_.add(p);
        // Scored against the action of the window it is credited to.
        if (open_.optimal) {
            correct = (m.value == 1) == *open_.optimal;
        }
        if (tutorial_) {
            if (const auto e = tutorial_->press(open_.index, m.value)) {
                prompt_ended(*e);
                // The press came: the agent goes on after its usual interval.
                clock_.close_sooner(scheduler_->now(), std::chrono::microseconds(std::llround(open_.interval_ms * 1000.0)));
                if (!clock_.paused()) {
                    step_timer_->wait_until(clock_.deadline(), weakly([](TrainingSession& me) { me.close_step(); }));
                }
            }
        }
    } else {
        carried_[credited].push_back(p); // not scored: its step is not taken yet
    }
    seen_seqs_.insert(m.seq);
    ++presses_;
    store([row = rows::Feedback{id_, p, credited, correct}](SQLite::Database& db) { rows::insert(db, row); },
        [self = shared_from_this(), seq = m.seq](bool ok) {
            self->send(ok ? protocol::ack_message(seq)
                          : protocol::error_message("feedback " + std::to_string(seq) + " was not stored; resend it"));
        });
}

bool TrainingSession::finish_available(std::int64_t shown) const
{
    const auto& min = spec_->stop.finish_after;
    return shown >= min.steps && active_us_ >= std::llround(min.seconds * 1e6);
}

void TrainingSession::on_finish(const protocol::FinishMessage& m, std::int64_t received_us)
{
    if (seen_seqs_.contains(m.seq)) {
        return ack_after_queue(m.seq);
    }
    if (!taking_input()) {
        return; // the page hears "ended"
    }
    if (!spec_->stop.finish_button) {
        send(protocol::error_message("this block cannot be finished by the participant"));
        return;
    }
    seen_seqs_.insert(m.seq);
    const bool accepted = finish_available(steps_shown());
    store([row = rows::FinishRequest{id_, m.seq, m.step, steps_shown(), static_cast<double>(active_us_) / 1000.0,
                                     accepted, m.client_time_ms, received_us}](SQLite::Database& db) {
              rows::insert(db, row);
          },
          [self = shared_from_this(), seq = m.seq, accepted](bool ok) {
              if (!ok) {
                  return self->send(protocol::error_message("finish " + std::to_string(seq) + " was not stored; resend it"));
              }
              self->send(protocol::ack_message(seq));
              if (!accepted) {
                  self->send(protocol::encode("finish_refused", {{"seq", seq}}));
              }
          });
    if (!accepted) {
        return; // recorded; the block goes on
    }
    if (tutorial_) {
        if (const auto e = tutorial_->finished(steps_shown() - 1)) {
            prompt_ended(*e);
        }
    }
    if (clock_.paused()) {
        resume_window(); // the confirmation's pause ends here: store it
    }
    if (state_ == State::stepping) {
        close_step(Next::stop);
    }
    end("finish_button", true);
}

json TrainingSession::prompt_json(const training::TutorialPrompt& p)
{
    return {{"id", p.id}, {"ask", training::prompt_ask_name(p.ask)}, {"text", study::parse_rich_text(p.text)}};
}

void TrainingSession::prompt_shown(const training::TutorialPrompt& p, std::int64_t index)
{
    store([row = rows::PromptShown{id_, p.id, index, training::prompt_ask_name(p.ask), now_us()}](SQLite::Database& db) {
        rows::insert(db, row);
    });
}

void TrainingSession::prompt_ended(const PromptEnd& e)
{
    const std::string& said = e.outcome == PromptOutcome::missed ? e.prompt->missed_text : e.prompt->done_text;
    send(protocol::encode("prompt_end", {{"id", e.prompt->id},
                                         {"outcome", prompt_outcome_name(e.outcome)},
                                         {"text", said.empty() ? json::array() : study::parse_rich_text(said)}}));
    store([row = rows::PromptEnded{id_, e.prompt->id, e.step, prompt_outcome_name(e.outcome), now_us()}](
              SQLite::Database& db) { rows::update(db, row); });
}

void TrainingSession::on_suggest(const protocol::SuggestMessage& m, std::int64_t received_us)
{
    if (seen_seqs_.contains(m.seq)) {
        return ack_after_queue(m.seq);
    }
    if (!taking_input()) {
        return keep_after_end({m.seq, m.step, std::nullopt, m.action, m.input, m.client_time_ms, received_us});
    }
    if (!action_input()) {
        send(protocol::error_message("this block takes reward and punishment, not action suggestions; suggestion " +
                                     std::to_string(m.seq) + " was not counted"));
        return;
    }
    const auto action = agent_->suggestible_action(m.action);
    if (!action) {
        send(protocol::error_message("\"" + m.action + "\" is not an action you can suggest here"));
        return;
    }
    // The suggestion is for the agent's next action, from the state on
    // screen (docs/PROTOCOL.md): the step after the one shown.
    const bool stepping = state_ == State::stepping;
    if (!stepping && completed_ == 0) {
        send(protocol::error_message("no step is on screen yet; suggestion " + std::to_string(m.seq) +
                                     " was not counted"));
        return;
    }
    const std::int64_t shown = stepping ? open_.index : completed_ - 1;
    if (m.step > shown) {
        send(protocol::error_message("suggestion names step " + std::to_string(m.step) +
                                     " but the last step shown is " + std::to_string(shown)));
        return;
    }
    const std::int64_t credited = shown + 1;
    const bool matched = pending_ && pending_->action == *action;
    const std::optional<bool> correct = agent_->optimal(*action); // in the state on screen
    suggestions_[credited].push_back({m.seq, *action});
    seen_seqs_.insert(m.seq);
    ++presses_;
    store([row = rows::Suggestion{id_, m.seq, m.step, credited, m.action, matched, correct,
                                  std::string(protocol::to_string(m.input)), m.client_time_ms, received_us}](
              SQLite::Database& db) { rows::insert(db, row); },
        [self = shared_from_this(), seq = m.seq](bool ok) {
            self->send(ok ? protocol::ack_message(seq)
                          : protocol::error_message("suggestion " + std::to_string(seq) + " was not stored; resend it"));
        });
}

void TrainingSession::on_rendered(const protocol::RenderedMessage& m, std::int64_t received_us)
{
    // Only a step this session sent can have been drawn.
    const bool sent = m.step < completed_ || (open_.sent_us > 0 && m.step <= open_.index);
    if (!sent) {
        send(protocol::error_message("step " + std::to_string(m.step) + " was never sent"));
        return;
    }
    store([row = rows::Render{id_, m.step, m.frame_time_ms, m.drawn_ms, received_us}](SQLite::Database& db) {
        rows::insert(db, row);
    });
}

void TrainingSession::send_ping()
{
    if (!peer_ || over()) {
        return;
    }
    const std::int64_t id = next_ping_id_++;
    pings_[id] = now_us();
    while (pings_.size() > pings_kept) {
        pings_.erase(pings_.begin());
    }
    send(protocol::encode("ping", {{"id", id}}));
    ping_timer_->wait_until(scheduler_->now() + ping_every, weakly([](TrainingSession& me) { me.send_ping(); }));
}

void TrainingSession::on_pong(const protocol::PongMessage& m, std::int64_t received_us)
{
    const auto it = pings_.find(m.id);
    if (it == pings_.end()) {
        return;
    }
    const std::int64_t sent = it->second;
    pings_.erase(it);
    const std::int64_t rtt = received_us - sent;
    // The page read its clock about halfway between our send and receive.
    const double offset_ms = m.client_time_ms - static_cast<double>(sent + received_us) / 2000.0;
    if (!best_clock_ || rtt < best_clock_->first) {
        best_clock_ = {rtt, offset_ms};
    }
    store([row = rows::ClockSample{id_, m.id, sent, m.client_time_ms, received_us, rtt, offset_ms}](
              SQLite::Database& db) { rows::insert(db, row); });
}

// ---- plumbing ----------------------------------------------------------------------------

void TrainingSession::send(const std::string& text)
{
    if (peer_) {
        peer_->send(text);
    }
}

void TrainingSession::store(std::function<void(SQLite::Database&)> apply) { store_->add(std::move(apply)); }

void TrainingSession::store(std::function<void(SQLite::Database&)> apply, std::function<void(bool ok)> then)
{
    store_->add(std::move(apply), std::move(then));
}

bool TrainingSession::can_store() const
{
    return !store_->failing() && unstored_steps_ < max_unstored_steps;
}

void TrainingSession::on_storage(bool failing)
{
    if (failing) {
        // The block waits for its rows: the page says "saving, please wait".
        if (state_ == State::stepping) {
            pause_window("saving");
        } else if (state_ == State::idle && peer_) {
            send(protocol::encode("paused", {{"reason", "saving"}}));
        }
        return;
    }
    if (state_ == State::stepping && clock_.paused() && peer_ && !page_paused_) {
        resume_window();
    } else if (state_ == State::idle && peer_) {
        send(protocol::encode("resumed", json::object()));
    }
    maybe_begin();
}

void TrainingSession::on_step_stored()
{
    if (state_ == State::idle && peer_ && !page_paused_ && can_store() && unstored_steps_ == max_unstored_steps - 1) {
        // The step loop had stopped at the bound; the page had been told.
        send(protocol::encode("resumed", json::object()));
    }
    maybe_begin();
}

} // namespace clicker::session
