#include "server/flow/flow_engine.hpp"

#include "server/auth/id_source.hpp"
#include "server/auth/random_token.hpp"
#include "server/clock/wall_clock.hpp"
#include "server/flow/assignment.hpp"
#include "server/flow/bonuses.hpp"
#include "server/flow/participant_rows.hpp"
#include "server/flow/submission.hpp"
#include "server/participants/completion_target.hpp"
#include "server/storage/writer.hpp"
#include "server/study/phase_kind.hpp"
#include "server/study/seeds.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <random>

namespace clicker::flow {

namespace {

using nlohmann::json;
using Writes = rows::Writes;

void event(Writes& w, const std::string& pid, std::int64_t at, const std::string& what, int phase, const json& detail)
{
    rows::add(w, rows::Event{pid, at, what, phase, detail});
}

void update_participant(Writes& w, const Participant& p, std::int64_t now)
{
    rows::add(w, rows::Progress{p.id, std::string(to_string(p.status)), p.current, p.attempt, now, p.finished()});
}

void phase_result(Writes& w, const Participant& p, const study::ResolvedPhase& phase, int attempt,
                  study::PhaseOutcome outcome, const json& result, std::int64_t now)
{
    rows::add(w, rows::PhaseResult{p.id, phase.index, attempt, phase.id, phase.type, std::string(to_string(outcome)),
                                   result, now});
}

// The kind's own rows (consents, survey answers, screenings) and the pastes any page may report.
void detail_rows(Writes& w, const Participant& p, const study::ResolvedPhase& phase, const study::PhaseKind& kind,
                 const json& result, std::int64_t now)
{
    kind.rows(phase, p.id, result, now, w);
    if (result.contains("paste_events") && !result["paste_events"].empty()) {
        rows::add(w, rows::Pastes{p.id, phase.index, result["paste_events"]});
    }
}

// The participant's status once a phase ends with `outcome` (started and
// active participants go on).
std::optional<Status> final_status(study::PhaseOutcome outcome)
{
    switch (outcome) {
    case study::PhaseOutcome::declined: return Status::declined;
    case study::PhaseOutcome::screened_out: return Status::screened_out;
    // A status of its own would need the participants table rebuilt (its
    // CHECK constraint); the outcome page is told apart by outcome_name.
    case study::PhaseOutcome::requirements_not_met: return Status::screened_out;
    case study::PhaseOutcome::excluded: return Status::excluded;
    default: return std::nullopt;
    }
}

} // namespace

FlowEngine::FlowEngine(const study::Study& study, storage::Writer& writer, Clock clock, FlowLimits limits)
    : study_(study), writer_(writer), clock_(std::move(clock)), limits_(limits), starts_(limits.starts),
      fill_(study.cells.size(), 0)
{
    if (!clock_) {
        clock_ = clock::wall_now_us;
    }
}

FlowEngine::~FlowEngine() = default;

void FlowEngine::commit(Writes writes, std::function<void(bool)> done)
{
    storage::WriteJob job;
    job.apply = [writes = std::move(writes)](SQLite::Database& db) {
        for (const auto& w : writes) {
            w(db);
        }
    };
    job.done = [done](bool ok, const std::string& error) {
        if (!ok) {
            spdlog::warn("flow write failed: {}", error);
        }
        done(ok);
    };
    if (!writer_.submit(std::move(job))) {
        done(false);
    }
}

const study::ResolvedPhase* FlowEngine::current_phase(const Participant& p) const
{
    if (p.current < 0 || p.current >= static_cast<int>(p.phases().size())) {
        return nullptr;
    }
    return &p.phases()[static_cast<std::size_t>(p.current)];
}

const study::PhaseKind& FlowEngine::kind_of(const study::ResolvedPhase& phase) const
{
    // load_study refused any type the catalog does not know.
    return *study_.phase_kinds->find(phase.type);
}

json FlowEngine::outcome_view(const Participant& p, const std::string& kind) const
{
    json out{{"kind", kind}, {"page", json::array()}, {"code", ""}, {"target", participants::CompletionTarget{}.to_json()}};
    const auto it = study_.outcomes.find(kind);
    if (it == study_.outcomes.end()) {
        return out;
    }
    out["page"] = study::rendered_text(study_, it->second.page);
    if (kind == "already_done" || kind == "abandoned") {
        return out;
    }
    out["code"] = it->second.code;
    const participants::ReturnInfo who{p.source, p.external_id, p.session_ref, p.return_to};
    // MTurk's form needs a field besides assignmentId: a token derived from the seed.
    const std::string token = std::to_string(study::derive_seed(p.seed, "completion_token") >> 16);
    out["target"] = participants::completion_target(study_.recruitment, who, it->second.code, token).to_json();
    return out;
}

std::string FlowEngine::outcome_name(const Participant& p) const
{
    const auto ended = p.accepted.find({p.current, p.attempt});
    if (p.status == Status::screened_out && ended != p.accepted.end() &&
        ended->second == study::PhaseOutcome::requirements_not_met) {
        return "requirements_not_met";
    }
    return std::string(to_string(p.status));
}

json FlowEngine::refusal_view(const Participant& p, const std::string& outcome) const
{
    return {{"study", {{"title", study_.title}}},
            {"strings", study_.strings},
            {"status", "refused"},
            {"phase", {{"index", p.current}, {"type", "outcome"}, {"outcome", outcome_view(p, outcome)}}}};
}

json FlowEngine::phase_view(const Participant& p, const study::ResolvedPhase& phase) const
{
    json v{{"index", phase.index}, {"type", phase.type}, {"id", phase.id}, {"params", phase.params()}, {"attempt", p.attempt}};
    // Any phase may open with a text ("intro"); its kind renders the rest.
    json& params = v["params"];
    if (params.contains("intro") && params["intro"].is_string()) {
        params["intro"] = study::rendered_text(study_, params["intro"].get<std::string>());
    }
    const study::ViewContext context{study_, p.phases(), [this, &p](const std::string& outcome) { return outcome_view(p, outcome); }};
    kind_of(phase).view(phase, context, v);
    return v;
}

json FlowEngine::view_of(const Participant& p) const
{
    json v{{"study", {{"title", study_.title}}},
           {"strings", study_.strings},
           {"status", to_string(p.status)},
           {"phase_count", p.cell >= 0 ? static_cast<int>(p.phases().size()) : 0}};
    if (p.preview()) {
        v["researcher_preview"] = true; // the page says so; nothing of it counts
    }
    if (p.finished() && p.status != Status::completed) {
        v["phase"] = {{"index", p.current}, {"type", "outcome"}, {"outcome", outcome_view(p, outcome_name(p))}};
        return v;
    }
    if (const auto* phase = current_phase(p)) {
        v["phase"] = phase_view(p, *phase);
    }
    return v;
}

void FlowEngine::count_in_fill(const Participant& p, int delta)
{
    const bool counted = (p.status == Status::completed || p.status == Status::active) && !p.preview();
    if (counted && p.cell >= 0 && p.cell < static_cast<int>(fill_.size())) {
        fill_[static_cast<std::size_t>(p.cell)] += delta;
    }
}

void FlowEngine::replace(Participant& p, Participant next)
{
    if (withdrawn_.count(p.id) > 0) {
        return; // being withdrawn: its rows are about to go, nothing to count or index
    }
    const bool ends = !p.finished() && next.finished();
    count_in_fill(p, -1);
    p = std::move(next);
    count_in_fill(p, +1);
    registry_.reindex(p);
    if (ends && participant_done_) {
        participant_done_(p.id);
    }
}

void FlowEngine::release_timed_out(Writes& writes)
{
    const std::int64_t now = clock_();
    const std::int64_t limit = static_cast<std::int64_t>(study_.timeout_minutes) * 60 * 1000000;
    for (const auto& p : registry_.active_before(now - limit)) {
        if (p->busy) {
            continue;
        }
        Participant next = *p;
        next.status = Status::abandoned;
        update_participant(writes, next, now);
        event(writes, next.id, now, "abandoned", next.current, json::object());
        replace(*p, std::move(next));
    }
}

void FlowEngine::evict_idle_unconsented()
{
    // Someone who has not consented for as long as the study's timeout is
    // gone; their row stays, and a return reads it again.
    const std::int64_t limit = static_cast<std::int64_t>(study_.timeout_minutes) * 60 * 1000000;
    for (const auto& p : registry_.unconsented_before(clock_() - limit)) {
        if (!p->busy && p->persisted && p->waiting.empty()) {
            registry_.remove(*p);
        }
    }
}

std::vector<int> FlowEngine::cell_fill()
{
    std::lock_guard lock(mutex_);
    Writes writes;
    release_timed_out(writes);
    if (!writes.empty()) {
        commit(std::move(writes), [](bool) {});
    }
    return fill_;
}

std::size_t FlowEngine::participants_in_memory()
{
    std::lock_guard lock(mutex_);
    return registry_.size();
}

void FlowEngine::advance(Participant& p, study::PhaseOutcome outcome, Writes& writes)
{
    const std::int64_t now = clock_();
    p.last_active_us = now;
    if (const auto status = final_status(outcome)) {
        p.status = *status;
    } else if (outcome == study::PhaseOutcome::retry) {
        ++p.attempt;
    } else {
        ++p.current;
        p.attempt = 0;
        const auto* next = current_phase(p);
        if (next && kind_of(*next).ends() == study::PhaseEnd::completion) {
            p.status = Status::completed;
            rows::add(writes, rows::Bonuses{p.id, evaluate_bonuses(study_.bonuses, p.phases(), p.summary_numbers), now});
        }
    }
    update_participant(writes, p, now);
    event(writes, p.id, now, p.finished() ? "finished" : "phase", p.current,
          {{"outcome", to_string(outcome)}, {"status", to_string(p.status)}});
}

void FlowEngine::resolve(Participant& p)
{
    std::vector<study::StudyError> errors;
    if (p.cell >= 0 && p.cell < static_cast<int>(study_.cells.size())) {
        auto phases = study::resolve_flow(study_, study_.cells[static_cast<std::size_t>(p.cell)], p.seed, errors).phases;
        params_pool_.share(phases);
        p.flow = std::make_shared<const Participant::Phases>(std::move(phases));
        return;
    }
    if (p.cell >= 0) {
        spdlog::warn("participant {} names cell {}, which this study no longer has", p.id, p.cell);
    }
    Participant::Phases first{study::resolve_first_phase(study_, p.seed, errors)};
    params_pool_.share(first);
    p.flow = std::make_shared<const Participant::Phases>(std::move(first));
}

void FlowEngine::load(rows::Lookup lookup, std::function<void()> then)
{
    auto found = std::make_shared<std::vector<std::shared_ptr<Participant>>>();
    storage::WriteJob job;
    job.apply = [found, lookup = std::move(lookup), study = study_.name](SQLite::Database& db) {
        *found = rows::read_named(db, study, lookup);
    };
    job.done = [this, found, then = std::move(then)](bool ok, const std::string& error) {
        if (!ok) {
            spdlog::warn("flow: a participant could not be read: {}", error);
        }
        {
            std::lock_guard lock(mutex_);
            for (auto& p : *found) {
                if (withdrawn_.count(p->id) > 0) {
                    continue; // read before its delete ran
                }
                resolve(*p);
                registry_.add(std::move(p)); // one loaded meanwhile by another request stays
            }
        }
        then();
    };
    if (!writer_.submit(std::move(job))) {
        then();
    }
}

void FlowEngine::start(const std::map<std::string, std::string>& query, const std::string& cookie_token,
                       const std::string& client, ReplyFn reply)
{
    Lock lock(mutex_);
    evict_idle_unconsented();
    const participants::IdentityResult who = participants::identify(study_.recruitment, query);
    rows::Lookup missing;
    if (!cookie_token.empty() && !registry_.by_token_digest(auth::token_digest(cookie_token))) {
        missing.token_digest = auth::token_digest(cookie_token);
    }
    if (who.identity && !who.identity->external_id.empty() &&
        !registry_.by_external(who.identity->source, who.identity->external_id)) {
        missing.source = who.identity->source;
        missing.external_id = who.identity->external_id;
    }
    if (missing.token_digest.empty() && missing.external_id.empty()) {
        return start_loaded(query, cookie_token, client, std::move(reply), std::move(lock), false);
    }
    // Not in memory: read them first. A start that names the people a read
    // under way names (a page sending its start twice, a panel's retries)
    // waits for that read and pays nothing for it: it finds them, or, like
    // any new participant, pays when it creates one.
    std::string read_key = missing.token_digest;
    read_key.append(1, '\0').append(missing.source).append(1, '\0').append(missing.external_id);
    if (const auto pending = pending_reads_.find(read_key); pending != pending_reads_.end()) {
        pending->second.emplace_back([this, query, cookie_token, client, reply = std::move(reply)]() mutable {
            start_loaded(query, cookie_token, client, std::move(reply), Lock(mutex_), false);
        });
        return;
    }
    // Reading costs a write job, so a client naming unknown people pays from
    // its start budget as a new one would (once: a new participant found
    // missing is not charged again).
    if (!starts_.take(client, clock_())) {
        lock.unlock();
        reply({429, {{"error", "too many starts from your address; please wait a minute and try again"}}, ""});
        return;
    }
    pending_reads_[read_key];
    lock.unlock();
    load(std::move(missing), [this, read_key, query, cookie_token, client, reply = std::move(reply)]() mutable {
        start_loaded(query, cookie_token, client, std::move(reply), Lock(mutex_), true);
        std::vector<std::function<void()>> waiting;
        {
            Lock after(mutex_);
            if (const auto pending = pending_reads_.find(read_key); pending != pending_reads_.end()) {
                waiting = std::move(pending->second);
                pending_reads_.erase(pending);
            }
        }
        for (auto& start_waiting : waiting) {
            start_waiting();
        }
    });
}

void FlowEngine::start_loaded(const std::map<std::string, std::string>& query, const std::string& cookie_token,
                              const std::string& client, ReplyFn reply, Lock lock, bool start_paid)
{
    const participants::IdentityResult who = participants::identify(study_.recruitment, query);
    const bool landing_with_id = who.identity && !who.identity->external_id.empty();
    const auto by_cookie = cookie_token.empty() ? nullptr : registry_.by_token_digest(auth::token_digest(cookie_token));
    // Resume by cookie unless the link names someone else.
    if (by_cookie && by_cookie->persisted &&
        (!landing_with_id || (who.identity->source == by_cookie->source &&
                              who.identity->external_id == by_cookie->external_id))) {
        if (!by_cookie->finished()) {
            by_cookie->last_active_us = clock_();
            registry_.reindex(*by_cookie);
        }
        Reply r{200, {{"resumed", true}, {"view", view_of(*by_cookie)}}, cookie_token};
        lock.unlock();
        reply(std::move(r));
        return;
    }
    if (!who.identity) {
        lock.unlock();
        reply({400, {{"error", who.error}}, ""});
        return;
    }
    const participants::Identity& id = *who.identity;
    if (id.preview) {
        lock.unlock();
        reply({200, {{"preview", true}, {"view", {{"study", {{"title", study_.title}}}, {"strings", study_.strings}}}}, ""});
        return;
    }
    if (!id.external_id.empty()) {
        if (const auto p = registry_.by_external(id.source, id.external_id)) {
            // A panel id is not a credential: only the same submission (the
            // panel's study and session ids) may continue without the cookie;
            // anyone else hears they started elsewhere, and nobody's data moves.
            if (id.study_ref != p->study_ref || id.session_ref != p->session_ref) {
                Writes writes;
                event(writes, p->id, clock_(), "start_refused", p->current,
                      {{"reason", "another_browser"}, {"study_ref", id.study_ref}, {"session_ref", id.session_ref},
                       {"had_cookie", !cookie_token.empty()}});
                const json view = refusal_view(*p, "started_elsewhere");
                lock.unlock();
                commit(std::move(writes), [reply = std::move(reply), view](bool) {
                    reply({200, {{"resumed", false}, {"refused", "started_elsewhere"}, {"view", view}}, ""});
                });
                return;
            }
            if (!p->persisted) {
                p->waiting.push_back([this, p, reply] {
                    // Runs with the mutex held, after the first start's commit.
                    resume(p, true, reply);
                });
                return;
            }
            return resume(p, true, std::move(reply));
        }
    }
    create(id, client, std::move(reply), std::move(lock), start_paid);
}

void FlowEngine::resume(const std::shared_ptr<Participant>& p, bool new_browser, ReplyFn reply)
{
    // Called with the mutex held; answers after the start counter committed.
    const std::int64_t now = clock_();
    Writes writes;
    rows::add(writes, rows::Restart{p->id});
    event(writes, p->id, now, "resumed", p->current, json::object());
    if (new_browser && p->token.empty()) {
        // The cookie this process never saw (it was set before a restart):
        // the new browser gets a new one, and the old cookie stops working.
        p->token = ids_->token();
        p->token_digest = auth::token_digest(p->token);
        rows::add(writes, rows::TokenChange{p->id, p->token_digest});
    }
    if (!p->finished()) {
        p->last_active_us = now;
    }
    registry_.reindex(*p);
    json body{{"resumed", true}};
    body["view"] = view_of(*p);
    if (p->status == Status::completed) {
        body["view"]["phase"] = {{"index", p->current}, {"type", "outcome"}, {"outcome", outcome_view(*p, "already_done")}};
    }
    commit(std::move(writes), [r = std::move(reply), body, token = p->token](bool ok) {
        r(ok ? Reply{200, body, token} : Reply{503, {{"error", "could not save; try again"}}, ""});
    });
}

void FlowEngine::start_preview(int cell, ReplyFn reply)
{
    if (cell < 0 || cell >= static_cast<int>(study_.cells.size())) {
        reply({400, {{"error", "this study's cells are 0 to " + std::to_string(study_.cells.size() - 1)}}, ""});
        return;
    }
    participants::Identity direct;
    direct.source = "direct";
    // A signed-in researcher, not a stranger's start: no address budget to pay (start_paid).
    create(direct, "", std::move(reply), Lock(mutex_), true, cell);
}

void FlowEngine::create(const participants::Identity& id, const std::string& client, ReplyFn reply, Lock lock,
                        bool start_paid, int preview_cell)
{
    if (registry_.unconsented() >= limits_.max_unconsented) {
        lock.unlock();
        reply({503, {{"error", "too many people are starting at once; please try again in a few minutes"}}, ""});
        return;
    }
    if (!start_paid && !starts_.take(client, clock_())) {
        lock.unlock();
        reply({429, {{"error", "too many starts from your address; please wait a minute and try again"}}, ""});
        return;
    }
    auto p = std::make_shared<Participant>();
    p->id = ids_->uuid();
    p->token = ids_->token();
    p->token_digest = auth::token_digest(p->token);
    p->source = id.source;
    p->external_id = id.external_id;
    p->study_ref = id.study_ref;
    p->session_ref = id.session_ref;
    p->return_to = id.return_to;
    p->seed = ids_->seed(); // below 2^63: a non-negative SQLite INTEGER
    p->preview_cell = preview_cell;
    resolve(*p);
    p->last_active_us = clock_();
    registry_.add(p);
    Writes writes;
    rows::add(writes, rows::NewParticipant{p->id, p->token_digest, study_.name, p->source, p->seed, p->last_active_us,
                                           p->external_id, p->study_ref, p->session_ref, p->return_to, preview_cell});
    event(writes, p->id, p->last_active_us, "started", 0,
          p->preview() ? json{{"source", p->source}, {"preview_cell", preview_cell}} : json{{"source", p->source}});
    lock.unlock();
    commit(std::move(writes), [this, p, reply](bool ok) {
        Lock after_commit(mutex_);
        auto waiting = std::move(p->waiting);
        p->waiting.clear();
        if (!ok) {
            registry_.remove(*p);
            after_commit.unlock();
            reply({503, {{"error", "could not save; try again"}}, ""});
            return; // the waiting starts retry from the page
        }
        p->persisted = true;
        const Reply first{200, {{"resumed", false}, {"view", view_of(*p)}}, p->token};
        for (auto& w : waiting) {
            w();
        }
        after_commit.unlock();
        reply(first);
    });
}

void FlowEngine::view(const std::string& token, ReplyFn reply)
{
    Lock lock(mutex_);
    const std::string digest = token.empty() ? std::string() : auth::token_digest(token);
    auto answer = [this](const std::shared_ptr<Participant>& p) -> Reply {
        if (!p || !p->persisted) {
            return {401, {{"error", "no participant; open the study link again"}}, ""};
        }
        if (!p->finished()) {
            p->last_active_us = clock_();
            registry_.reindex(*p);
        }
        return {200, view_of(*p), ""};
    };
    if (token.empty()) {
        lock.unlock();
        return reply(answer(nullptr));
    }
    if (const auto p = registry_.by_token_digest(digest)) {
        Reply r = answer(p);
        lock.unlock();
        return reply(std::move(r));
    }
    lock.unlock();
    load({digest, "", ""}, [this, digest, answer, reply = std::move(reply)] {
        Lock again(mutex_);
        Reply r = answer(registry_.by_token_digest(digest));
        again.unlock();
        reply(std::move(r));
    });
}

void FlowEngine::submit(const std::string& token, int index, const json& body, ReplyFn reply)
{
    Lock lock(mutex_);
    if (token.empty()) {
        lock.unlock();
        reply({401, {{"error", "no participant; open the study link again"}}, ""});
        return;
    }
    const std::string digest = auth::token_digest(token);
    if (const auto p = registry_.by_token_digest(digest)) {
        return submit_loaded(p, index, body, std::move(reply), std::move(lock));
    }
    lock.unlock();
    load({digest, "", ""}, [this, digest, index, body, reply = std::move(reply)]() mutable {
        Lock again(mutex_);
        submit_loaded(registry_.by_token_digest(digest), index, body, std::move(reply), std::move(again));
    });
}

void FlowEngine::submit_loaded(const std::shared_ptr<Participant>& p, int index, const json& body, ReplyFn reply,
                               Lock lock)
{
    if (!p || !p->persisted) {
        lock.unlock();
        reply({401, {{"error", "no participant; open the study link again"}}, ""});
        return;
    }
    // The page echoes the attempt its view showed: a whole number no larger
    // than the current one (an earlier one names a submission already
    // accepted). Anything else is refused before it can reach a row.
    int attempt = p->attempt;
    if (body.is_object() && body.contains("attempt")) {
        const json& a = body["attempt"];
        if (!a.is_number_integer() || (a.is_number_unsigned() ? a.get<std::uint64_t>() > static_cast<std::uint64_t>(p->attempt)
                                                               : a.get<std::int64_t>() < 0 || a.get<std::int64_t>() > p->attempt)) {
            lock.unlock();
            reply({422, {{"errors", json::array({{{"item", "attempt"}, {"message", "'attempt' must be the attempt the page was shown"}}})}}, ""});
            return;
        }
        attempt = static_cast<int>(a.get<std::int64_t>());
    }
    if (const auto done = p->accepted.find({index, attempt}); done != p->accepted.end()) {
        Reply r{200, {{"accepted", true}, {"duplicate", true}, {"outcome", to_string(done->second)}, {"view", view_of(*p)}}, ""};
        lock.unlock();
        reply(std::move(r));
        return;
    }
    if (p->busy) {
        lock.unlock();
        reply({409, {{"error", "a submission is being saved"}, {"retry", true}}, ""});
        return;
    }
    const auto* phase = current_phase(*p);
    if (p->finished() || !phase || index != p->current || attempt != p->attempt) {
        Reply r{409, {{"error", "not the current phase"}, {"view", view_of(*p)}}, ""};
        lock.unlock();
        reply(std::move(r));
        return;
    }
    const study::PhaseKind& kind = kind_of(*phase);
    if (kind.ends() != study::PhaseEnd::page) {
        Reply r{409, {{"error", "this phase ends on the server"}, {"view", view_of(*p)}}, ""};
        lock.unlock();
        reply(std::move(r));
        return;
    }
    const study::Submission check = check_submission(*phase, study_, body);
    if (!check.ok) {
        lock.unlock();
        reply({422, {{"errors", check.errors}}, ""});
        return;
    }
    Participant next = *p;
    next.waiting.clear();
    const std::int64_t now = clock_();
    Writes writes;
    phase_result(writes, next, *phase, attempt, check.outcome, check.result, now);
    detail_rows(writes, next, *phase, kind, check.result, now);
    next.accepted[{index, attempt}] = check.outcome;
    next.summary_numbers[index] = summary_numbers_of(check.result);
    if (phase->type == "consent" && check.outcome == study::PhaseOutcome::next) {
        // Assignment happens once, here; resumes never change it.
        release_timed_out(writes);
        // A preview runs the cell the researcher chose; balancing never sees it.
        next.cell = p->preview() ? p->preview_cell : choose_cell(fill_, study_.design.balanced, p->seed);
        std::vector<study::StudyError> errors;
        study::ResolvedFlow flow = study::resolve_flow(study_, study_.cells[static_cast<std::size_t>(next.cell)], p->seed, errors);
        params_pool_.share(flow.phases);
        next.flow = std::make_shared<const Participant::Phases>(std::move(flow.phases));
        next.status = Status::active;
        const auto& cell = study_.cells[static_cast<std::size_t>(next.cell)];
        rows::add(writes, rows::Assignment{p->id, next.cell, study::cell_label(study_.design, cell),
                                           json{{"cell", cell.to_json()}, {"orders", flow.orders}}.dump(), now});
        event(writes, p->id, now, "assigned", 0, {{"cell", next.cell}});
    }
    advance(next, check.outcome, writes);
    p->busy = true;
    lock.unlock(); // commit may call back at once (queue full), and the callback locks
    commit(std::move(writes), [this, p, next = std::move(next), reply, outcome = check.outcome](bool ok) mutable {
        Lock after_commit(mutex_);
        p->busy = false;
        if (!ok) {
            after_commit.unlock();
            reply({503, {{"error", "could not save; try again"}}, ""});
            return;
        }
        next.waiting = std::move(p->waiting);
        next.persisted = true;
        next.busy = false;
        replace(*p, std::move(next));
        Reply r{200, {{"accepted", true}, {"duplicate", false}, {"outcome", to_string(outcome)}, {"view", view_of(*p)}}, ""};
        after_commit.unlock();
        reply(std::move(r));
    });
}

std::optional<TrainingAssignment> FlowEngine::current_training(std::string_view token)
{
    std::lock_guard lock(mutex_);
    const auto found = token.empty() ? nullptr : registry_.by_token_digest(auth::token_digest(token));
    if (!found) {
        return std::nullopt;
    }
    auto& p = *found;
    const auto* phase = current_phase(p);
    if (!p.persisted || p.finished() || !phase || !study_.phase_kinds->runs_block(phase->type)) {
        return std::nullopt;
    }
    p.last_active_us = clock_();
    registry_.reindex(p);
    TrainingAssignment a;
    a.participant_id = p.id;
    a.phase_index = phase->index;
    a.phase_type = phase->type;
    a.block = phase->params().value("block", json::object());
    a.seed = study::derive_seed(phase->seed, "attempt", static_cast<std::uint64_t>(p.attempt));
    a.attempt = p.attempt;
    return a;
}

void FlowEngine::training_finished(const TrainingAssignment& assignment, const TrainingOutcome& outcome,
                                   std::function<void(bool ok)> done)
{
    std::unique_lock lock(mutex_);
    const auto p = registry_.by_id(assignment.participant_id);
    if (!p) {
        lock.unlock();
        done(false);
        return;
    }
    if (p->accepted.count({assignment.phase_index, assignment.attempt})) {
        lock.unlock();
        done(true); // already recorded: never twice
        return;
    }
    const auto* phase = current_phase(*p);
    if (p->busy || p->finished() || !phase || phase->index != assignment.phase_index || p->attempt != assignment.attempt) {
        lock.unlock();
        done(false);
        return;
    }
    const study::PhaseOutcome result_outcome = kind_of(*phase).block_outcome(*phase, assignment.attempt, outcome.passed);
    const json result{{"stop_reason", outcome.stop_reason}, {"passed", outcome.passed}, {"summary", outcome.summary}};
    Participant next = *p;
    next.waiting.clear();
    const std::int64_t now = clock_();
    Writes writes;
    phase_result(writes, next, *phase, assignment.attempt, result_outcome, result, now);
    next.accepted[{assignment.phase_index, assignment.attempt}] = result_outcome;
    next.summary_numbers[assignment.phase_index] = summary_numbers_of(result);
    advance(next, result_outcome, writes);
    p->busy = true;
    lock.unlock();
    commit(std::move(writes), [this, p, next = std::move(next), done = std::move(done)](bool ok) mutable {
        std::unique_lock l(mutex_);
        p->busy = false;
        if (ok) {
            next.waiting = std::move(p->waiting);
            next.persisted = true;
            next.busy = false;
            replace(*p, std::move(next));
        }
        l.unlock();
        done(ok);
    });
}

void FlowEngine::restore(SQLite::Database& db)
{
    std::lock_guard lock(mutex_);
    fill_ = rows::read_cell_fill(db, study_.name, study_.cells.size());
    for (auto& p : rows::read_active(db, study_.name)) {
        resolve(*p);
        registry_.add(std::move(p));
    }
    // Databases from before digests kept the cookies themselves.
    const auto upgrades = rows::tokens_to_digest(db);
    if (!upgrades.empty()) {
        Writes writes;
        for (const auto& change : upgrades) {
            rows::add(writes, change);
            if (const auto p = registry_.by_id(change.participant_id)) {
                p->token_digest = change.token_digest;
                registry_.reindex(*p);
            }
        }
        spdlog::info("storing {} participant cookies as digests", upgrades.size());
        commit(std::move(writes), [](bool ok) {
            if (!ok) {
                spdlog::error("the participant cookies could not be stored as digests");
            }
        });
    }
}

} // namespace clicker::flow
