#include "server/practice/practice_service.hpp"

#include "learner/sokoban/world.hpp"
#include "server/clock/wall_clock.hpp"
#include "server/practice/control_practice.hpp"
#include "server/practice/feedback_practice.hpp"
#include "server/practice/practice_block.hpp"
#include "server/practice/practice_store.hpp"
#include "server/practice/request_budget.hpp"
#include "server/practice/sokoban_json.hpp"
#include "server/protocol/input_rate.hpp"
#include "server/storage/writer.hpp"
#include "server/study/study.hpp"

#include <SQLiteCpp/Database.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <optional>
#include <stdexcept>

namespace clicker::practice {

namespace sokoban = learner::sokoban;
using nlohmann::json;

struct PracticeService::Entry {
    flow::TrainingAssignment assignment;
    PracticeKey key;
    PracticeBlock block;
    std::shared_ptr<const sokoban::World> world;
    std::optional<ControlPractice> control;
    std::optional<FeedbackPractice> feedback;
    json environment;
    json texts;
    std::int64_t last_seq = -1;
    json last;           // what the last accepted request did, for its resend
    bool loaded = false; // the stored rows were replayed
    bool busy = false;   // a write (or the load) is in flight
    bool ended = false;  // training_finished committed
    RequestBudget budget{protocol::inputs_per_second, protocol::input_burst};
};

namespace {

constexpr std::int64_t max_seq = std::int64_t{1} << 50;

std::string key_string(const PracticeKey& k)
{
    return k.participant_id + "\n" + std::to_string(k.phase_index) + "\n" + std::to_string(k.attempt);
}

PracticeReply error(int status, std::string message, bool retry = false)
{
    json body{{"error", std::move(message)}};
    if (retry) {
        body["retry"] = true;
    }
    return {status, std::move(body)};
}

Cells cells_of(const sokoban::World& w, learner::StateId s)
{
    const auto a = w.agent(s);
    const auto b = w.box(s);
    return {a.x, a.y, b.x, b.y};
}

std::string optimal_list(const sokoban::World& w, learner::StateId s)
{
    std::string out;
    for (const auto a : w.optimal_actions(s)) {
        out += (out.empty() ? "" : ",") + std::string(sokoban::action_name(a));
    }
    return out;
}

// The fields every input carries; nullopt (and `problem` set) when malformed.
struct InputFields {
    std::int64_t seq = 0;
    std::string input;
    double client_time_ms = 0;
};

std::optional<InputFields> input_fields(const json& body, std::string& problem)
{
    InputFields f;
    const auto seq = body.find("seq");
    if (seq == body.end() || !seq->is_number_integer() || seq->get<std::int64_t>() < 0 ||
        seq->get<std::int64_t>() > max_seq) {
        problem = "expected \"seq\", the page's input counter (a whole number >= 0)";
        return std::nullopt;
    }
    f.seq = seq->get<std::int64_t>();
    const auto input = body.find("input");
    if (input == body.end() || !input->is_string() || (*input != "key" && *input != "button")) {
        problem = "expected \"input\": \"key\" or \"button\"";
        return std::nullopt;
    }
    f.input = input->get<std::string>();
    const auto t = body.find("client_time_ms");
    if (t == body.end() || !t->is_number() || !std::isfinite(t->get<double>()) || t->get<double>() < 0) {
        problem = "expected \"client_time_ms\", the page's clock at the input (a number >= 0)";
        return std::nullopt;
    }
    f.client_time_ms = t->get<double>();
    return f;
}

json summary_of(const std::optional<ControlPractice>& c,
                const std::optional<FeedbackPractice>& f)
{
    if (c) {
        return {{"wins", c->wins()}, {"losses", c->losses()}, {"moves", c->moves()}, {"episodes", c->episode()}};
    }
    return {{"method", method_name(f->method())},
            {"answers", f->answered()},
            {"correct", f->correct_answers()},
            {"streak", f->streak()},
            {"cycles", f->answered() / f->sequence().size()}};
}

} // namespace

PracticeService::PracticeService(flow::TrainingGateway& gateway, storage::Writer& writer, const study::Study& study,
                                 Clock clock)
    : gateway_(gateway), writer_(writer), study_(study), clock_(std::move(clock))
{
    if (!clock_) {
        clock_ = clock::wall_now_us;
    }
}

PracticeService::~PracticeService() = default;

void PracticeService::view(const std::string& token, PracticeReplyFn reply)
{
    handle(Request::view, token, json::object(), std::move(reply), 1);
}

void PracticeService::move(const std::string& token, const json& body, PracticeReplyFn reply)
{
    handle(Request::move, token, body, std::move(reply), 1);
}

void PracticeService::answer(const std::string& token, const json& body, PracticeReplyFn reply)
{
    handle(Request::answer, token, body, std::move(reply), 1);
}

void PracticeService::handle(Request request, const std::string& token, const json& body, PracticeReplyFn reply,
                             int loads_left)
{
    // Asked before taking our lock: the gateway has its own.
    const auto assignment = gateway_.current_training(token);
    const auto kind = assignment ? practice_kind(assignment->phase_type) : std::nullopt;
    if (!kind) {
        reply({409, {{"error", "no practice phase is open for this participant"}, {"practice", false}}});
        return;
    }
    if (request != Request::view) {
        const auto index = body.find("phase_index");
        if (index == body.end() || !index->is_number_integer() ||
            index->get<std::int64_t>() != assignment->phase_index) {
            reply({409, {{"error", "not the current phase"}, {"practice", true}, {"phase_index", assignment->phase_index}}});
            return;
        }
        if ((request == Request::move) != (*kind == PracticeKind::control)) {
            reply(error(409, request == Request::move ? "this practice phase takes answers, not moves"
                                                      : "this practice phase takes moves, not answers"));
            return;
        }
    }
    const PracticeKey key{assignment->participant_id, assignment->phase_index, assignment->attempt};
    std::unique_lock lock(mutex_);
    auto& slot = entries_[key_string(key)];
    if (!slot) {
        auto parsed = parse_practice_block(*kind, assignment->block, "/block");
        if (!parsed.block) {
            entries_.erase(key_string(key));
            lock.unlock();
            spdlog::error("practice phase {} has an invalid block: {}", key.phase_index,
                          parsed.errors.empty() ? "" : parsed.errors.front().path + ": " + parsed.errors.front().message);
            reply(error(500, "this practice phase cannot run (the study's block is invalid)"));
            return;
        }
        auto e = std::make_shared<Entry>();
        e->assignment = *assignment;
        e->key = key;
        e->block = std::move(*parsed.block);
        e->world = std::make_shared<const sokoban::World>(e->block.layout);
        if (*kind == PracticeKind::control) {
            e->control.emplace(e->world, e->block.wins, e->block.losses, assignment->seed);
        } else {
            e->feedback.emplace(e->world, e->block.method, e->block.required_streak, e->block.sequence_length,
                                e->block.sequence_seed.value_or(assignment->seed));
        }
        e->environment = environment_json(*e->world);
        e->texts = {{"passed", study::rendered_text(study_, e->block.passed_text)},
                    {"retry", study::rendered_text(study_, e->block.retry_text)}};
        slot = std::move(e);
    }
    const auto entry = slot;
    // A request re-run after the load (loads_left 0) was counted already.
    if (loads_left > 0 && !entry->budget.take(clock_())) {
        lock.unlock();
        reply(error(429, "too many requests; slow down", true));
        return;
    }
    if (entry->busy) {
        lock.unlock();
        reply(error(409, "the last input is still being saved", true));
        return;
    }
    if (!entry->loaded) {
        if (loads_left <= 0) {
            lock.unlock();
            reply(error(503, "could not read the practice so far; try again", true));
            return;
        }
        load(entry, lock, request, token, body, std::move(reply), loads_left - 1);
        return;
    }
    const bool passed = entry->control ? entry->control->passed() : entry->feedback->passed();
    if (passed && !entry->ended) {
        // Stored, but the phase's end is not yet: (re)try it, whatever was asked.
        json v = view_of(*entry);
        v["last"] = entry->last;
        v["duplicate"] = request != Request::view;
        finish(entry, lock, std::move(v), std::move(reply));
        return;
    }
    if (request == Request::view) {
        json v = view_of(*entry);
        lock.unlock();
        reply({200, std::move(v)});
    } else if (request == Request::move) {
        do_move(entry, lock, body, std::move(reply));
    } else {
        do_answer(entry, lock, body, std::move(reply));
    }
}

json PracticeService::view_of(const Entry& e) const
{
    const auto& a = e.assignment;
    json v{{"phase_index", a.phase_index},
           {"type", a.phase_type},
           {"attempt", a.attempt},
           {"seq", e.last_seq},
           {"environment", e.environment},
           {"labels", e.block.labels},
           {"texts", e.texts},
           {"ended", e.ended}};
    const auto& w = *e.world;
    if (e.control) {
        const auto& c = *e.control;
        v["passed"] = c.passed();
        v["state"] = state_json(w, c.state());
        v["control"] = {{"wins", c.wins()},
                        {"losses", c.losses()},
                        {"wins_needed", c.wins_needed()},
                        {"losses_needed", c.losses_needed()},
                        {"episode", c.episode()},
                        {"moves", c.moves()}};
    } else {
        const auto& f = *e.feedback;
        const auto item = f.current();
        v["passed"] = f.passed();
        v["state"] = state_json(w, item.step.state);
        const auto key = [&](const char* name, const char* fallback) {
            const auto it = e.block.keys.find(name);
            return it != e.block.keys.end() && it->is_string() ? it->get<std::string>() : std::string(fallback);
        };
        v["feedback"] = {{"method", method_name(f.method())},
                         {"keys", {{"reward", key("reward", "p")}, {"punish", key("punish", "n")}}},
                         {"streak", f.streak()},
                         {"required_streak", f.required_streak()},
                         {"answered", f.answered()},
                         {"length", f.sequence().size()},
                         {"item",
                          {{"number", f.answered()},
                           {"position", item.position},
                           {"cycle", item.cycle},
                           {"state", state_json(w, item.step.state)},
                           {"action", sokoban::action_name(item.step.action)},
                           {"next_state", state_json(w, item.step.next_state)}}}};
    }
    return v;
}

void PracticeService::load(const std::shared_ptr<Entry>& entry, std::unique_lock<std::mutex>& lock, Request request,
                           const std::string& token, const json& body, PracticeReplyFn reply, int loads_left)
{
    entry->busy = true;
    const PracticeKey key = entry->key;
    const bool control = entry->control.has_value();
    lock.unlock();
    auto moves = std::make_shared<std::vector<MoveRow>>();
    auto answers = std::make_shared<std::vector<AnswerRow>>();
    storage::WriteJob job;
    job.apply = [key, control, moves, answers](SQLite::Database& db) {
        if (control) {
            *moves = load_moves(db, key);
        } else {
            *answers = load_answers(db, key);
        }
    };
    job.done = [this, entry, moves, answers, request, token, body, reply, loads_left](bool ok, const std::string& why) {
        {
            std::lock_guard l(mutex_);
            entry->busy = false;
            if (ok) {
                // Replaying the stored inputs through the same seeded game
                // gives back the state the participant saw.
                for (const auto& row : *moves) {
                    if (const auto m = parse_move(row.action)) {
                        entry->control->move(*m);
                        entry->last_seq = row.client_seq;
                    }
                }
                for (const auto& row : *answers) {
                    PracticeAnswer a;
                    if (row.answer == "reward" || row.answer == "punish") {
                        a.feedback = row.answer == "reward" ? learner::Feedback::reward : learner::Feedback::punish;
                    } else {
                        a.suggestion = parse_move(row.answer);
                    }
                    try {
                        entry->feedback->answer(a);
                        entry->last_seq = row.client_seq;
                    } catch (const std::invalid_argument&) {
                        spdlog::warn("practice answer {} does not fit the phase's method; skipped", row.client_seq);
                    }
                }
                entry->loaded = true;
            }
        }
        if (!ok) {
            spdlog::warn("practice load failed: {}", why);
        }
        handle(request, token, body, reply, ok ? loads_left : 0);
    };
    if (!writer_.submit(std::move(job))) {
        lock.lock();
        entry->busy = false;
        lock.unlock();
        reply(error(503, "the server is busy; try again", true));
    }
}

void PracticeService::do_move(const std::shared_ptr<Entry>& entry, std::unique_lock<std::mutex>& lock,
                              const json& body, PracticeReplyFn reply)
{
    std::string problem;
    const auto fields = input_fields(body, problem);
    const auto action = body.find("action");
    const auto m = action != body.end() && action->is_string() ? parse_move(action->get<std::string>()) : std::nullopt;
    if (!fields || !m) {
        lock.unlock();
        reply(error(400, fields ? "expected \"action\": \"north\", \"south\", \"east\" or \"west\"" : problem));
        return;
    }
    if (fields->seq <= entry->last_seq) {
        json v = view_of(*entry);
        v["duplicate"] = true;
        if (fields->seq == entry->last_seq) {
            v["last"] = entry->last;
        }
        lock.unlock();
        reply({200, std::move(v)});
        return;
    }
    ControlPractice next = *entry->control;
    const MoveOutcome out = next.move(*m);
    const auto& w = *entry->world;
    MoveRow row;
    row.client_seq = fields->seq;
    row.episode = out.episode;
    row.before = cells_of(w, out.before);
    row.action = std::string(sokoban::action_name(out.action));
    row.after = cells_of(w, out.after);
    row.result = std::string(result_name(out.result));
    row.wins = next.wins();
    row.losses = next.losses();
    row.input = fields->input;
    row.client_time_ms = fields->client_time_ms;
    row.received_us = clock_();
    json last{{"seq", fields->seq},
              {"action", row.action},
              {"result", row.result},
              {"episode", out.episode},
              {"before", state_json(w, out.before)},
              {"after", state_json(w, out.after)}};
    store_input(
        entry, lock, [key = entry->key, row](SQLite::Database& db) { insert_move(db, key, row); }, fields->seq,
        std::move(last), "move",
        [next = std::move(next)](Entry& e) {
            e.control = next;
            return e.control->passed();
        },
        std::move(reply));
}

void PracticeService::do_answer(const std::shared_ptr<Entry>& entry, std::unique_lock<std::mutex>& lock,
                                const json& body, PracticeReplyFn reply)
{
    std::string problem;
    const auto fields = input_fields(body, problem);
    if (!fields) {
        lock.unlock();
        reply(error(400, problem));
        return;
    }
    const bool sfra = entry->feedback->method() == PracticeMethod::sfra;
    PracticeAnswer a;
    std::string answer_name;
    if (sfra) {
        const auto f = body.find("feedback");
        if (f == body.end() || !f->is_string() || (*f != "reward" && *f != "punish")) {
            lock.unlock();
            reply(error(400, "expected \"feedback\": \"reward\" or \"punish\""));
            return;
        }
        answer_name = f->get<std::string>();
        a.feedback = answer_name == "reward" ? learner::Feedback::reward : learner::Feedback::punish;
    } else {
        const auto act = body.find("action");
        a.suggestion = act != body.end() && act->is_string() ? parse_move(act->get<std::string>()) : std::nullopt;
        if (!a.suggestion) {
            lock.unlock();
            reply(error(400, "expected \"action\": \"north\", \"south\", \"east\" or \"west\""));
            return;
        }
        answer_name = std::string(sokoban::action_name(*a.suggestion));
    }
    if (fields->seq <= entry->last_seq) {
        json v = view_of(*entry);
        v["duplicate"] = true;
        if (fields->seq == entry->last_seq) {
            v["last"] = entry->last;
        }
        lock.unlock();
        reply({200, std::move(v)});
        return;
    }
    const auto item = body.find("item");
    if (item == body.end() || !item->is_number_integer() ||
        item->get<std::int64_t>() != static_cast<std::int64_t>(entry->feedback->answered())) {
        json v = view_of(*entry);
        lock.unlock();
        reply({409, {{"error", "that item is no longer shown"}, {"view", std::move(v)}}});
        return;
    }
    FeedbackPractice next = *entry->feedback;
    const AnswerOutcome out = next.answer(a);
    const auto& w = *entry->world;
    AnswerRow row;
    row.client_seq = fields->seq;
    row.method = std::string(method_name(next.method()));
    row.position = out.item.position;
    row.cycle = out.item.cycle;
    row.state = cells_of(w, out.item.step.state);
    row.action = std::string(sokoban::action_name(out.item.step.action));
    row.optimal_actions = optimal_list(w, out.item.step.state);
    row.answer = answer_name;
    row.correct = out.correct;
    row.streak = out.streak;
    row.input = fields->input;
    row.client_time_ms = fields->client_time_ms;
    row.received_us = clock_();
    json last{{"seq", fields->seq},
              {"item", item->get<std::int64_t>()},
              {"answer", answer_name},
              {"correct", out.correct},
              {"streak", out.streak}};
    store_input(
        entry, lock, [key = entry->key, row](SQLite::Database& db) { insert_answer(db, key, row); }, fields->seq,
        std::move(last), "answer",
        [next = std::move(next)](Entry& e) {
            e.feedback = next;
            return e.feedback->passed();
        },
        std::move(reply));
}

void PracticeService::store_input(const std::shared_ptr<Entry>& entry, std::unique_lock<std::mutex>& lock,
                                  std::function<void(SQLite::Database&)> apply, std::int64_t seq, json last,
                                  const char* what, std::function<bool(Entry&)> adopt, PracticeReplyFn reply)
{
    // The entry stays busy (further inputs wait) until the row is stored;
    // only then does the game move on, so a failed write changes nothing.
    entry->busy = true;
    lock.unlock();
    storage::WriteJob job;
    job.apply = std::move(apply);
    job.done = [this, entry, seq, last = std::move(last), what, adopt = std::move(adopt),
                reply](bool ok, const std::string& why) mutable {
        std::unique_lock l(mutex_);
        entry->busy = false;
        if (!ok) {
            l.unlock();
            spdlog::warn("practice {} not stored: {}", what, why);
            reply(error(503, "could not save; try again", true));
            return;
        }
        const bool passed = adopt(*entry);
        entry->last_seq = seq;
        entry->last = last;
        json v = view_of(*entry);
        v["last"] = last;
        v["duplicate"] = false;
        if (passed) {
            finish(entry, l, std::move(v), std::move(reply));
            return;
        }
        l.unlock();
        reply({200, std::move(v)});
    };
    if (!writer_.submit(std::move(job))) {
        lock.lock();
        entry->busy = false;
        lock.unlock();
        reply(error(503, "the server is busy; try again", true));
    }
}

void PracticeService::finish(const std::shared_ptr<Entry>& entry, std::unique_lock<std::mutex>& lock, json body,
                             PracticeReplyFn reply)
{
    entry->busy = true;
    const flow::TrainingAssignment assignment = entry->assignment;
    const flow::TrainingOutcome outcome{"passed", true, summary_of(entry->control, entry->feedback)};
    lock.unlock();
    gateway_.training_finished(assignment, outcome, [this, entry, body = std::move(body), reply](bool ok) mutable {
        {
            std::lock_guard l(mutex_);
            entry->busy = false;
            if (ok) {
                entry->ended = true;
                // The flow has moved on; nothing will ask for this attempt again.
                const auto it = entries_.find(key_string(entry->key));
                if (it != entries_.end() && it->second == entry) {
                    entries_.erase(it);
                }
            }
        }
        if (!ok) {
            reply(error(503, "could not save the end of the practice; try again", true));
            return;
        }
        body["ended"] = true;
        reply({200, std::move(body)});
    });
}

} // namespace clicker::practice
