#include "server/flow/flow_engine.hpp"

#include "server/flow/assignment.hpp"
#include "server/flow/colour_plates.hpp"
#include "server/flow/submission.hpp"
#include "server/participants/completion_target.hpp"
#include "server/session/id_source.hpp"
#include "server/storage/writer.hpp"
#include "server/study/rich_text.hpp"
#include "server/study/seeds.hpp"

#include <SQLiteCpp/Database.h>
#include <SQLiteCpp/Statement.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <random>

namespace clicker::flow {

namespace {

using nlohmann::json;
using Writes = std::vector<std::function<void(SQLite::Database&)>>;

std::string external_key(const std::string& source, const std::string& id) { return source + "\n" + id; }

std::optional<std::string> opt(const std::string& s) { return s.empty() ? std::nullopt : std::optional<std::string>(s); }

void bind_text(SQLite::Statement& st, int i, const std::optional<std::string>& v)
{
    if (v) {
        st.bind(i, *v);
    } else {
        st.bind(i);
    }
}

json plates_for(const study::ResolvedPhase& phase)
{
    const json& p = phase.params;
    return generate_plates(phase.seed, p.value("red_green_plates", 1), p.value("task_colours", json::array()));
}

void event(Writes& w, const std::string& pid, std::int64_t at, const std::string& what, int phase, const json& detail)
{
    w.push_back([=](SQLite::Database& db) {
        SQLite::Statement st(db, "INSERT INTO flow_events (participant_id, at_us, event, phase_index, detail) VALUES (?,?,?,?,?)");
        st.bind(1, pid);
        st.bind(2, static_cast<std::int64_t>(at));
        st.bind(3, what);
        st.bind(4, phase);
        st.bind(5, detail.dump());
        st.exec();
    });
}

void update_participant(Writes& w, const Participant& p, std::int64_t now)
{
    w.push_back([id = p.id, status = p.status, current = p.current, attempt = p.attempt, now,
                 finished = p.finished()](SQLite::Database& db) {
        SQLite::Statement st(db, "UPDATE participants SET status = ?, current_phase = ?, attempt = ?, last_active_us = ?, "
                                 "finished_us = CASE WHEN ? THEN ? ELSE finished_us END WHERE participant_id = ?");
        st.bind(1, status);
        st.bind(2, current);
        st.bind(3, attempt);
        st.bind(4, static_cast<std::int64_t>(now));
        st.bind(5, finished ? 1 : 0);
        st.bind(6, static_cast<std::int64_t>(now));
        st.bind(7, id);
        st.exec();
    });
}

void phase_result(Writes& w, const Participant& p, const study::ResolvedPhase& phase, int attempt,
                  const std::string& outcome, const json& result, std::int64_t now)
{
    w.push_back([=, id = p.id](SQLite::Database& db) {
        SQLite::Statement st(db, "INSERT INTO phase_results (participant_id, phase_index, attempt, phase_id, phase_type, "
                                 "outcome, result, time_on_page_ms, submitted_us) VALUES (?,?,?,?,?,?,?,?,?)");
        st.bind(1, id);
        st.bind(2, phase.index);
        st.bind(3, attempt);
        st.bind(4, phase.id);
        st.bind(5, phase.type);
        st.bind(6, outcome);
        st.bind(7, result.dump());
        if (result.contains("time_on_page_ms")) {
            st.bind(8, static_cast<std::int64_t>(result["time_on_page_ms"].get<std::int64_t>()));
        } else {
            st.bind(8);
        }
        st.bind(9, static_cast<std::int64_t>(now));
        st.exec();
    });
}

void detail_rows(Writes& w, const Participant& p, const study::ResolvedPhase& phase, const json& result, std::int64_t now)
{
    const std::string id = p.id;
    const int index = phase.index;
    if (phase.type == "consent") {
        w.push_back([=](SQLite::Database& db) {
            SQLite::Statement st(db, "INSERT INTO consents (participant_id, version, agreed, answered_us) VALUES (?,?,?,?)");
            st.bind(1, id);
            st.bind(2, result.value("version", ""));
            st.bind(3, result.value("agree", false) ? 1 : 0);
            st.bind(4, static_cast<std::int64_t>(now));
            st.exec();
        });
    } else if (phase.type == "survey") {
        w.push_back([=](SQLite::Database& db) {
            SQLite::Statement st(db, "INSERT INTO survey_responses (participant_id, phase_index, item_id, item_type, value, "
                                     "other_text, wording, attention_check, attention_pass) VALUES (?,?,?,?,?,?,?,?,?)");
            for (const auto& row : result.value("items", json::array())) {
                st.reset();
                st.clearBindings();
                st.bind(1, id);
                st.bind(2, index);
                st.bind(3, row.value("item", ""));
                st.bind(4, row.value("type", ""));
                bind_text(st, 5, row["value"].is_null() ? std::nullopt : std::optional<std::string>(row["value"].dump()));
                bind_text(st, 6, opt(row.value("other", "")));
                st.bind(7, row.value("wording", ""));
                st.bind(8, row.value("attention_check", false) ? 1 : 0);
                if (row.contains("attention_pass")) {
                    st.bind(9, row["attention_pass"].get<bool>() ? 1 : 0);
                } else {
                    st.bind(9);
                }
                st.exec();
            }
        });
    } else if (phase.type == "colour_vision") {
        w.push_back([=, plates = plates_for(phase)](SQLite::Database& db) {
            SQLite::Statement st(db, "INSERT INTO screenings (participant_id, phase_index, kind, passed, plates, answers) "
                                     "VALUES (?,?,'colour_vision',?,?,?)");
            st.bind(1, id);
            st.bind(2, index);
            st.bind(3, result.value("passed", false) ? 1 : 0);
            st.bind(4, plates.dump());
            st.bind(5, result.value("answers", json::object()).dump());
            st.exec();
        });
    }
    if (result.contains("paste_events") && !result["paste_events"].empty()) {
        w.push_back([=](SQLite::Database& db) {
            SQLite::Statement st(db, "INSERT OR IGNORE INTO paste_events (participant_id, phase_index, item_id, seq, "
                                     "client_time_ms, length) VALUES (?,?,?,?,?,?)");
            int seq = 0;
            for (const auto& e : result["paste_events"]) {
                st.reset();
                st.bind(1, id);
                st.bind(2, index);
                st.bind(3, e.value("item", ""));
                st.bind(4, seq++);
                st.bind(5, e.value("t", 0.0));
                st.bind(6, e.value("length", 0));
                st.exec();
            }
        });
    }
}

} // namespace

FlowEngine::FlowEngine(const study::Study& study, storage::Writer& writer, Clock clock)
    : study_(study), writer_(writer), clock_(std::move(clock))
{
    if (!clock_) {
        clock_ = [] {
            return std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::system_clock::now().time_since_epoch())
                .count();
        };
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

json FlowEngine::text(const std::string& file, const Participant&) const
{
    const auto it = study_.texts.find(file);
    return it == study_.texts.end() ? json::array() : study::parse_rich_text(it->second);
}

json FlowEngine::outcome_view(const Participant& p, const std::string& kind) const
{
    json out{{"kind", kind}, {"page", json::array()}, {"code", ""}, {"target", participants::CompletionTarget{}.to_json()}};
    const auto it = study_.outcomes.find(kind);
    if (it == study_.outcomes.end()) {
        return out;
    }
    out["page"] = text(it->second.page, p);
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

json FlowEngine::phase_view(const Participant& p, const study::ResolvedPhase& phase) const
{
    json params = phase.params;
    if (phase.type == "consent" && params.contains("text")) {
        params["text"] = text(params["text"].get<std::string>(), p);
    }
    if (params.contains("intro") && params["intro"].is_string()) {
        params["intro"] = text(params["intro"].get<std::string>(), p);
    }
    if (phase.type == "instructions") {
        json pages = json::array();
        for (const auto& f : params.value("pages", json::array())) {
            pages.push_back(text(f.get<std::string>(), p));
        }
        params["pages"] = pages;
    }
    if (phase.type == "survey") {
        for (auto& item : params["items"]) {
            if (item.value("type", "") == "likert" && item.contains("scale")) {
                item["points"] = study_.scales[item["scale"].get<std::string>()];
            }
            item.erase("attention_check"); // the page does not need the expected answer
        }
    }
    if (phase.type == "colour_vision") {
        params["plates"] = public_plates(plates_for(phase));
    }
    json v{{"index", phase.index}, {"type", phase.type}, {"id", phase.id}, {"params", params}, {"attempt", p.attempt}};
    if (phase.type == "training") {
        // "Block k of n" on the trainer's page: this block's place among the flow's training blocks.
        int number = 0;
        int count = 0;
        for (const auto& other : p.phases()) {
            if (other.type == "training") {
                ++count;
                number = other.index <= phase.index ? count : number;
            }
        }
        v["block_number"] = number;
        v["block_count"] = count;
    }
    if (phase.type == "completion") {
        v["outcome"] = outcome_view(p, "completed");
    }
    return v;
}

json FlowEngine::view_of(const Participant& p) const
{
    json v{{"study", {{"title", study_.title}}},
           {"strings", study_.strings},
           {"status", p.status},
           {"phase_count", p.cell >= 0 ? static_cast<int>(p.phases().size()) : 0}};
    if (p.finished() && p.status != "completed") {
        v["phase"] = {{"index", p.current}, {"type", "outcome"}, {"outcome", outcome_view(p, p.status)}};
        return v;
    }
    if (const auto* phase = current_phase(p)) {
        v["phase"] = phase_view(p, *phase);
    }
    return v;
}

std::vector<int> FlowEngine::fill_locked() const
{
    std::vector<int> fill(study_.cells.size(), 0);
    for (const auto& [id, p] : by_id_) {
        if (p->cell >= 0 && p->cell < static_cast<int>(fill.size()) && (p->status == "completed" || p->status == "active")) {
            ++fill[static_cast<std::size_t>(p->cell)];
        }
    }
    return fill;
}

void FlowEngine::release_timed_out(Writes& writes)
{
    const std::int64_t now = clock_();
    const std::int64_t limit = static_cast<std::int64_t>(study_.timeout_minutes) * 60 * 1000000;
    for (auto& [id, p] : by_id_) {
        if (p->status == "active" && !p->busy && now - p->last_active_us > limit) {
            p->status = "abandoned";
            update_participant(writes, *p, now);
            event(writes, p->id, now, "abandoned", p->current, json::object());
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
    return fill_locked();
}

std::size_t FlowEngine::participant_count()
{
    std::lock_guard lock(mutex_);
    return by_id_.size();
}

json FlowEngine::evaluate_bonuses(const Participant& p) const
{
    json out = json::array();
    for (const auto& rule : study_.bonuses) {
        std::vector<double> values;
        for (const auto& phase : p.phases()) {
            const auto r = p.results.find(phase.index);
            if (phase.type != rule.phase_type || r == p.results.end()) {
                continue;
            }
            const json& summary = r->second.value("summary", json::object());
            if (summary.contains(rule.metric) && summary[rule.metric].is_number()) {
                values.push_back(summary[rule.metric].get<double>());
            }
        }
        std::optional<double> value;
        if (!values.empty()) {
            double v = values.front();
            double sum = 0;
            for (const double x : values) {
                sum += x;
                v = rule.aggregate == "max" ? std::max(v, x) : rule.aggregate == "min" ? std::min(v, x) : v;
            }
            if (rule.aggregate == "mean") {
                v = sum / static_cast<double>(values.size());
            } else if (rule.aggregate == "last") {
                v = values.back();
            }
            value = v;
        }
        bool eligible = false;
        if (value) {
            const double t = rule.threshold;
            eligible = rule.op == ">" ? *value > t : rule.op == ">=" ? *value >= t : rule.op == "<" ? *value < t : *value <= t;
        }
        out.push_back({{"rule", rule.id}, {"metric", rule.metric}, {"value", value ? json(*value) : json()},
                       {"threshold", rule.threshold}, {"eligible", eligible}, {"amount", eligible ? rule.amount : "0"},
                       {"currency", rule.currency}, {"reason", rule.reason}});
    }
    return out;
}

void FlowEngine::advance(Participant& p, const std::string& outcome, Writes& writes)
{
    const std::int64_t now = clock_();
    p.last_active_us = now;
    if (outcome == "declined" || outcome == "screened_out" || outcome == "excluded") {
        p.status = outcome;
    } else if (outcome == "retry") {
        ++p.attempt;
    } else {
        ++p.current;
        p.attempt = 0;
        const auto* next = current_phase(p);
        if (next && next->type == "completion") {
            p.status = "completed";
            const json bonuses = evaluate_bonuses(p);
            writes.push_back([id = p.id, bonuses, now](SQLite::Database& db) {
                SQLite::Statement st(db, "INSERT OR REPLACE INTO bonuses (participant_id, rule_id, metric, value, threshold, "
                                         "eligible, amount, currency, reason, evaluated_us) VALUES (?,?,?,?,?,?,?,?,?,?)");
                for (const auto& b : bonuses) {
                    st.reset();
                    st.clearBindings();
                    st.bind(1, id);
                    st.bind(2, b["rule"].get<std::string>());
                    st.bind(3, b["metric"].get<std::string>());
                    if (b["value"].is_number()) {
                        st.bind(4, b["value"].get<double>());
                    } else {
                        st.bind(4);
                    }
                    st.bind(5, b["threshold"].get<double>());
                    st.bind(6, b["eligible"].get<bool>() ? 1 : 0);
                    st.bind(7, b["amount"].get<std::string>());
                    st.bind(8, b["currency"].get<std::string>());
                    st.bind(9, b["reason"].get<std::string>());
                    st.bind(10, static_cast<std::int64_t>(now));
                    st.exec();
                }
            });
        }
    }
    update_participant(writes, p, now);
    event(writes, p.id, now, p.finished() ? "finished" : "phase", p.current, {{"outcome", outcome}, {"status", p.status}});
}

void FlowEngine::start(const std::map<std::string, std::string>& query, const std::string& cookie_token, ReplyFn reply)
{
    std::unique_lock lock(mutex_);
    const participants::IdentityResult who = participants::identify(study_.recruitment, query);
    const bool landing_with_id = who.identity && !who.identity->external_id.empty();
    // Resume by cookie unless the link names someone else.
    if (const auto it = by_token_.find(cookie_token); !cookie_token.empty() && it != by_token_.end()) {
        const auto& p = it->second;
        const bool same = !landing_with_id || (who.identity->source == p->source && who.identity->external_id == p->external_id);
        if (same && p->persisted) {
            p->last_active_us = p->finished() ? p->last_active_us : clock_();
            reply({200, {{"resumed", true}, {"view", view_of(*p)}}, p->token});
            return;
        }
    }
    if (!who.identity) {
        reply({400, {{"error", who.error}}, ""});
        return;
    }
    const participants::Identity& id = *who.identity;
    if (id.preview) {
        reply({200, {{"preview", true}, {"view", {{"study", {{"title", study_.title}}}, {"strings", study_.strings}}}}, ""});
        return;
    }
    auto resume = [this](const std::shared_ptr<Participant>& p, ReplyFn r) {
        // Called with the mutex held; answers after the start counter committed.
        const bool already = p->status == "completed";
        Writes writes;
        writes.push_back([pid = p->id](SQLite::Database& db) {
            SQLite::Statement st(db, "UPDATE external_ids SET starts = starts + 1 WHERE participant_id = ?");
            st.bind(1, pid);
            st.exec();
        });
        event(writes, p->id, clock_(), "resumed", p->current, json::object());
        if (!p->finished()) {
            p->last_active_us = clock_();
        }
        json body{{"resumed", true}};
        body["view"] = view_of(*p);
        if (already) {
            body["view"]["phase"] = {{"index", p->current}, {"type", "outcome"}, {"outcome", outcome_view(*p, "already_done")}};
        }
        commit(std::move(writes), [r = std::move(r), body, token = p->token](bool ok) {
            r(ok ? Reply{200, body, token} : Reply{503, {{"error", "could not save; try again"}}, ""});
        });
    };
    if (!id.external_id.empty()) {
        if (const auto it = by_external_.find(external_key(id.source, id.external_id)); it != by_external_.end()) {
            const auto p = it->second;
            if (!p->persisted) {
                p->waiting.push_back([this, p, reply, resume] {
                    // Runs with the mutex held, after the first start's commit.
                    resume(p, reply);
                });
                return;
            }
            resume(p, std::move(reply));
            return;
        }
    }
    auto p = std::make_shared<Participant>();
    p->id = ids_->uuid();
    p->token = ids_->token();
    p->source = id.source;
    p->external_id = id.external_id;
    p->study_ref = id.study_ref;
    p->session_ref = id.session_ref;
    p->return_to = id.return_to;
    p->seed = ids_->seed(); // below 2^63: a non-negative SQLite INTEGER
    std::vector<study::StudyError> errors;
    p->flow = std::make_shared<const Participant::Phases>(Participant::Phases{study::resolve_first_phase(study_, p->seed, errors)});
    p->last_active_us = clock_();
    by_token_[p->token] = p;
    by_id_[p->id] = p;
    if (!p->external_id.empty()) {
        by_external_[external_key(p->source, p->external_id)] = p;
    }
    Writes writes;
    writes.push_back([q = *p, study = study_.name](SQLite::Database& db) {
        SQLite::Statement st(db, "INSERT INTO participants (participant_id, token, study, source, seed, status, created_us, "
                                 "last_active_us) VALUES (?,?,?,?,?,'started',?,?)");
        st.bind(1, q.id);
        st.bind(2, q.token);
        st.bind(3, study);
        st.bind(4, q.source);
        st.bind(5, static_cast<std::int64_t>(q.seed));
        st.bind(6, static_cast<std::int64_t>(q.last_active_us));
        st.bind(7, static_cast<std::int64_t>(q.last_active_us));
        st.exec();
        if (!q.external_id.empty()) {
            SQLite::Statement ex(db, "INSERT INTO external_ids (study, source, external_id, participant_id, study_ref, "
                                     "session_ref, return_to) VALUES (?,?,?,?,?,?,?)");
            ex.bind(1, study);
            ex.bind(2, q.source);
            ex.bind(3, q.external_id);
            ex.bind(4, q.id);
            bind_text(ex, 5, opt(q.study_ref));
            bind_text(ex, 6, opt(q.session_ref));
            bind_text(ex, 7, opt(q.return_to));
            ex.exec();
        }
    });
    event(writes, p->id, p->last_active_us, "started", 0, {{"source", p->source}});
    lock.unlock();
    commit(std::move(writes), [this, p, reply](bool ok) {
        std::unique_lock after_commit(mutex_);
        auto waiting = std::move(p->waiting);
        p->waiting.clear();
        if (!ok) {
            by_token_.erase(p->token);
            by_id_.erase(p->id);
            by_external_.erase(external_key(p->source, p->external_id));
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

Reply FlowEngine::view(const std::string& token)
{
    std::lock_guard lock(mutex_);
    const auto it = by_token_.find(token);
    if (token.empty() || it == by_token_.end() || !it->second->persisted) {
        return {401, {{"error", "no participant; open the study link again"}}, ""};
    }
    if (!it->second->finished()) {
        it->second->last_active_us = clock_();
    }
    return {200, view_of(*it->second), ""};
}

void FlowEngine::submit(const std::string& token, int index, const json& body, ReplyFn reply)
{
    std::unique_lock lock(mutex_);
    const auto it = by_token_.find(token);
    if (token.empty() || it == by_token_.end() || !it->second->persisted) {
        reply({401, {{"error", "no participant; open the study link again"}}, ""});
        return;
    }
    const auto p = it->second;
    // The page echoes the attempt its view showed: a whole number no larger
    // than the current one (an earlier one names a submission already
    // accepted). Anything else is refused before it can reach a row.
    int attempt = p->attempt;
    if (body.is_object() && body.contains("attempt")) {
        const json& a = body["attempt"];
        if (!a.is_number_integer() || (a.is_number_unsigned() ? a.get<std::uint64_t>() > static_cast<std::uint64_t>(p->attempt)
                                                               : a.get<std::int64_t>() < 0 || a.get<std::int64_t>() > p->attempt)) {
            reply({422, {{"errors", json::array({{{"item", "attempt"}, {"message", "'attempt' must be the attempt the page was shown"}}})}}, ""});
            return;
        }
        attempt = static_cast<int>(a.get<std::int64_t>());
    }
    if (const auto done = p->accepted.find({index, attempt}); done != p->accepted.end()) {
        reply({200, {{"accepted", true}, {"duplicate", true}, {"outcome", done->second}, {"view", view_of(*p)}}, ""});
        return;
    }
    if (p->busy) {
        reply({409, {{"error", "a submission is being saved"}, {"retry", true}}, ""});
        return;
    }
    const auto* phase = current_phase(*p);
    if (p->finished() || !phase || index != p->current || attempt != p->attempt) {
        reply({409, {{"error", "not the current phase"}, {"view", view_of(*p)}}, ""});
        return;
    }
    if (study::is_training_phase_type(phase->type) || phase->type == "completion") {
        reply({409, {{"error", "this phase ends on the server"}, {"view", view_of(*p)}}, ""});
        return;
    }
    const json plates = phase->type == "colour_vision" ? plates_for(*phase) : json();
    const SubmissionCheck check = check_submission(*phase, study_, body, plates);
    if (!check.ok) {
        reply({422, {{"errors", check.errors}}, ""});
        return;
    }
    Participant next = *p;
    next.waiting.clear();
    const std::int64_t now = clock_();
    Writes writes;
    phase_result(writes, next, *phase, attempt, check.outcome, check.result, now);
    detail_rows(writes, next, *phase, check.result, now);
    next.accepted[{index, attempt}] = check.outcome;
    next.results[index] = check.result;
    if (phase->type == "consent" && check.outcome == "next") {
        // Assignment happens once, here; resumes never change it.
        release_timed_out(writes);
        const auto fill = fill_locked();
        next.cell = choose_cell(fill, study_.design.balanced, p->seed);
        std::vector<study::StudyError> errors;
        const study::ResolvedFlow flow = study::resolve_flow(study_, study_.cells[static_cast<std::size_t>(next.cell)], p->seed, errors);
        next.flow = std::make_shared<const Participant::Phases>(flow.phases);
        next.status = "active";
        writes.push_back([id = p->id, cell = next.cell, label = study::cell_label(study_.design, study_.cells[static_cast<std::size_t>(next.cell)]),
                          orders = flow.orders, cell_json = study_.cells[static_cast<std::size_t>(next.cell)].to_json(), now](SQLite::Database& db) {
            SQLite::Statement st(db, "UPDATE participants SET cell = ?, cell_label = ?, flow = ?, assigned_us = ? WHERE participant_id = ?");
            st.bind(1, cell);
            st.bind(2, label);
            st.bind(3, json{{"cell", cell_json}, {"orders", orders}}.dump());
            st.bind(4, static_cast<std::int64_t>(now));
            st.bind(5, id);
            st.exec();
        });
        event(writes, p->id, now, "assigned", 0, {{"cell", next.cell}});
    }
    advance(next, check.outcome, writes);
    p->busy = true;
    lock.unlock(); // commit may call back at once (queue full), and the callback locks
    commit(std::move(writes), [this, p, next = std::move(next), reply, outcome = check.outcome](bool ok) mutable {
        std::unique_lock after_commit(mutex_);
        p->busy = false;
        if (!ok) {
            after_commit.unlock();
            reply({503, {{"error", "could not save; try again"}}, ""});
            return;
        }
        next.waiting = std::move(p->waiting);
        next.persisted = true;
        next.busy = false;
        *p = std::move(next);
        Reply r{200, {{"accepted", true}, {"duplicate", false}, {"outcome", outcome}, {"view", view_of(*p)}}, ""};
        after_commit.unlock();
        reply(std::move(r));
    });
}

std::optional<TrainingAssignment> FlowEngine::current_training(std::string_view token)
{
    std::lock_guard lock(mutex_);
    const auto it = by_token_.find(std::string(token));
    if (token.empty() || it == by_token_.end()) {
        return std::nullopt;
    }
    auto& p = *it->second;
    const auto* phase = current_phase(p);
    if (!p.persisted || p.finished() || !phase || !study::is_training_phase_type(phase->type)) {
        return std::nullopt;
    }
    p.last_active_us = clock_();
    TrainingAssignment a;
    a.participant_id = p.id;
    a.phase_index = phase->index;
    a.phase_type = phase->type;
    a.block = phase->params.value("block", json::object());
    a.seed = study::derive_seed(phase->seed, "attempt", static_cast<std::uint64_t>(p.attempt));
    a.attempt = p.attempt;
    return a;
}

void FlowEngine::training_finished(const TrainingAssignment& assignment, const TrainingOutcome& outcome,
                                   std::function<void(bool ok)> done)
{
    std::unique_lock lock(mutex_);
    const auto it = by_id_.find(assignment.participant_id);
    if (it == by_id_.end()) {
        lock.unlock();
        done(false);
        return;
    }
    const auto p = it->second;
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
    std::string result_outcome = "next";
    if (phase->type == "verification" && !outcome.passed) {
        const int attempts = phase->params.value("attempts", 2);
        result_outcome = assignment.attempt + 1 < attempts ? "retry" : "excluded";
    }
    const json result{{"stop_reason", outcome.stop_reason}, {"passed", outcome.passed}, {"summary", outcome.summary}};
    Participant next = *p;
    next.waiting.clear();
    const std::int64_t now = clock_();
    Writes writes;
    phase_result(writes, next, *phase, assignment.attempt, result_outcome, result, now);
    next.accepted[{assignment.phase_index, assignment.attempt}] = result_outcome;
    next.results[assignment.phase_index] = result;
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
            *p = std::move(next);
        }
        l.unlock();
        done(ok);
    });
}

void FlowEngine::restore(SQLite::Database& db)
{
    std::lock_guard lock(mutex_);
    SQLite::Statement q(db, "SELECT p.participant_id, p.token, p.source, p.seed, p.status, p.cell, p.current_phase, p.attempt, "
                            "p.last_active_us, e.external_id, e.study_ref, e.session_ref, e.return_to FROM participants p "
                            "LEFT JOIN external_ids e ON e.participant_id = p.participant_id WHERE p.study = ?");
    q.bind(1, study_.name);
    while (q.executeStep()) {
        auto p = std::make_shared<Participant>();
        p->id = q.getColumn(0).getString();
        p->token = q.getColumn(1).getString();
        p->source = q.getColumn(2).getString();
        p->seed = static_cast<std::uint64_t>(q.getColumn(3).getInt64());
        p->status = q.getColumn(4).getString();
        p->cell = q.getColumn(5).isNull() ? -1 : q.getColumn(5).getInt();
        p->current = q.getColumn(6).getInt();
        p->attempt = q.getColumn(7).getInt();
        p->last_active_us = q.getColumn(8).getInt64();
        p->external_id = q.getColumn(9).isNull() ? "" : q.getColumn(9).getString();
        p->study_ref = q.getColumn(10).isNull() ? "" : q.getColumn(10).getString();
        p->session_ref = q.getColumn(11).isNull() ? "" : q.getColumn(11).getString();
        p->return_to = q.getColumn(12).isNull() ? "" : q.getColumn(12).getString();
        p->persisted = true;
        std::vector<study::StudyError> errors;
        if (p->cell >= 0 && p->cell < static_cast<int>(study_.cells.size())) {
            p->flow = std::make_shared<const Participant::Phases>(
                study::resolve_flow(study_, study_.cells[static_cast<std::size_t>(p->cell)], p->seed, errors).phases);
        } else {
            if (p->cell >= 0) {
                spdlog::warn("participant {} names cell {}, which this study no longer has", p->id, p->cell);
            }
            p->flow = std::make_shared<const Participant::Phases>(Participant::Phases{study::resolve_first_phase(study_, p->seed, errors)});
        }
        by_token_[p->token] = p;
        by_id_[p->id] = p;
        if (!p->external_id.empty()) {
            by_external_[external_key(p->source, p->external_id)] = p;
        }
    }
    SQLite::Statement r(db, "SELECT r.participant_id, r.phase_index, r.attempt, r.outcome, r.result FROM phase_results r "
                            "JOIN participants p ON p.participant_id = r.participant_id WHERE p.study = ? "
                            "ORDER BY r.participant_id, r.phase_index, r.attempt");
    r.bind(1, study_.name);
    while (r.executeStep()) {
        const auto it = by_id_.find(r.getColumn(0).getString());
        if (it == by_id_.end()) {
            continue;
        }
        const int index = r.getColumn(1).getInt();
        it->second->accepted[{index, r.getColumn(2).getInt()}] = r.getColumn(3).getString();
        const json result = json::parse(r.getColumn(4).getString(), nullptr, false);
        it->second->results[index] = result.is_discarded() ? json::object() : result;
    }
}

} // namespace clicker::flow
