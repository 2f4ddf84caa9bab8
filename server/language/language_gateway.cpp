#include "server/language/language_gateway.hpp"

#include "learner/language/task_model.hpp"
#include "learner/sabl/strategy_set.hpp"
#include "server/clock/wall_clock.hpp"
#include "server/storage/writer.hpp"

#include <SQLiteCpp/SQLiteCpp.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <climits>
#include <map>
#include <optional>
#include <stdexcept>

namespace clicker::language {

using nlohmann::json;
using learner::language::TaskProbability;

namespace {

// The block's learner.task_prior object, or null.
const json* task_prior_of(const json& block)
{
    const auto learner = block.find("learner");
    if (learner == block.end() || !learner->is_object()) {
        return nullptr;
    }
    const auto prior = learner->find("task_prior");
    return prior != learner->end() && prior->is_object() ? &*prior : nullptr;
}

std::string string_or(const json& obj, const char* key, std::string fallback = {})
{
    const auto it = obj.find(key);
    return it != obj.end() && it->is_string() ? it->get<std::string>() : fallback;
}

// The strategy names and priors a goal_sabl block starts from: its own list, or the 2015 set.
json strategies_of(const json& learner)
{
    const auto it = learner.find("strategies");
    if (it != learner.end() && it->is_array() && !it->empty()) {
        return *it;
    }
    json out = json::array();
    const auto set = learner::sabl::default_2015_strategies();
    for (std::size_t k = 0; k < set.strategies.size(); ++k) {
        const auto& s = set.strategies[k];
        out.push_back({{"name", s.name}, {"mu_plus", s.mu_plus}, {"mu_minus", s.mu_minus}, {"epsilon", s.epsilon},
                       {"prior", set.prior[static_cast<Eigen::Index>(k)]}});
    }
    return out;
}

// The priors of `strategies` replaced by `beliefs` (renormalised over the
// listed names); false when a listed strategy has no carried value.
bool carry_into(json& strategies, const json& beliefs)
{
    double total = 0.0;
    for (const auto& s : strategies) {
        const auto it = beliefs.find(s.value("name", ""));
        if (it == beliefs.end() || !it->is_number() || it->get<double>() < 0.0) {
            return false;
        }
        total += it->get<double>();
    }
    if (!(total > 0.0)) {
        return false;
    }
    for (auto& s : strategies) {
        s["prior"] = beliefs[s.value("name", "")].get<double>() / total;
    }
    return true;
}

// The block's command: its own, or its environment's.
std::string command_of(const json& block, const learner::cleanup::Environment& environment)
{
    return string_or(block, "command", environment.command);
}

} // namespace

LanguageGateway::LanguageGateway(flow::TrainingGateway& study_engine, const study::StudyResources& resources,
                                 storage::Writer& writer, Clock clock)
    : study_engine_(study_engine), resources_(resources), writer_(writer),
      clock_(clock ? std::move(clock) : Clock(clock::wall_now_us)), dogs_(resources.data_files)
{
}

void LanguageGateway::restore(SQLite::Database& db)
{
    dogs_.restore(db);
    const std::string unfinished(unfinished_participant);
    SQLite::Statement s(db, "SELECT participant_id, phase_index, attempt FROM language_models WHERE " + unfinished);
    std::scoped_lock lock(mutex_);
    while (s.executeStep()) {
        learned_.emplace(s.getColumn(0).getString(), s.getColumn(1).getInt(), s.getColumn(2).getInt());
    }
    // Each dog's last ended block's strategy posterior, for `carry` blocks.
    SQLite::Statement c(db, "SELECT participant_id, json_extract(block, '$.learner.task_prior.language.dog'), "
                            "json_extract(summary, '$.strategy_beliefs'), phase_index, attempt FROM training_sessions "
                            "WHERE ended_us IS NOT NULL AND json_extract(summary, '$.strategy_beliefs') IS NOT NULL "
                            "AND json_extract(block, '$.learner.task_prior.language.dog') IS NOT NULL AND " +
                                unfinished + " ORDER BY ended_us, session_id");
    while (c.executeStep()) {
        json beliefs = json::parse(c.getColumn(2).getString(), nullptr, false);
        if (beliefs.is_object()) {
            carried_[{c.getColumn(0).getString(), c.getColumn(1).getString()}] =
                Carried{std::move(beliefs), c.getColumn(3).getInt(), c.getColumn(4).getInt()};
        }
    }
}

void LanguageGateway::forget(const std::string& participant_id)
{
    std::scoped_lock lock(mutex_);
    done_.insert(participant_id);
    dogs_.forget(participant_id); // after done_: a learning that checked it before has finished (mutex_)
    // The blocks they learned from are listed in done_ now.
    learned_.erase(learned_.lower_bound({participant_id, INT_MIN, INT_MIN}),
                   learned_.lower_bound({participant_id, INT_MAX, INT_MAX}));
    auto it = carried_.lower_bound({participant_id, ""});
    while (it != carried_.end() && it->first.first == participant_id) {
        it = carried_.erase(it);
    }
}

namespace {

bool asks_for_language(const std::optional<flow::TrainingAssignment>& assignment)
{
    const json* prior = assignment ? task_prior_of(assignment->block) : nullptr;
    return prior && string_or(*prior, "source") == "language";
}

} // namespace

std::optional<flow::TrainingAssignment> LanguageGateway::current_training(std::string_view participant_token)
{
    return with_language_prior(study_engine_.current_training(participant_token));
}

void LanguageGateway::current_training_then(std::string_view participant_token, AssignmentFn then)
{
    auto assignment = study_engine_.current_training(participant_token);
    if (!offload_ || !asks_for_language(assignment)) {
        return then(with_language_prior(std::move(assignment)));
    }
    offload_([this, assignment = std::move(assignment), then = std::move(then)]() mutable {
        then(with_language_prior(std::move(assignment)));
    });
}

std::optional<flow::TrainingAssignment>
LanguageGateway::with_language_prior(std::optional<flow::TrainingAssignment> assignment)
{
    if (!asks_for_language(assignment)) {
        return assignment;
    }
    const json* prior = task_prior_of(assignment->block);
    const std::string dog = string_or(*prior, "dog");
    json& learner_json = assignment->block["learner"];
    if (string_or(learner_json, "strategy_prior") == "carry" && !learner_json.contains("strategy_prior_from")) {
        std::optional<Carried> from;
        {
            std::scoped_lock lock(mutex_);
            if (const auto it = carried_.find({assignment->participant_id, dog}); it != carried_.end()) {
                from = it->second;
            }
        }
        json strategies = strategies_of(learner_json);
        if (from && carry_into(strategies, from->beliefs)) {
            learner_json["strategies"] = std::move(strategies);
            learner_json["strategy_prior_from"] = {{"phase_index", from->phase_index}, {"attempt", from->attempt}};
        }
    }
    const std::string pretrained = string_or(*prior, "pretrained");
    const auto* environment = resources_.environment(string_or(assignment->block, "environment"));
    json resolved;
    try {
        if (!environment) {
            throw std::invalid_argument("the study has no such environment");
        }
        const std::string command = command_of(assignment->block, *environment);
        std::map<std::string, double> by_task;
        for (const auto& t : dogs_.prior({assignment->participant_id, dog}, pretrained, command, environment->layout)) {
            by_task[t.task] = t.probability;
        }
        // The learner's hypotheses are the environment's list; a grounding
        // outside it cannot be learned, so the prior is renormalised over it.
        double total = 0.0;
        for (const auto& task : environment->task_hypotheses) {
            total += by_task.contains(task) ? by_task[task] : 0.0;
        }
        if (!(total > 0.0)) {
            throw std::invalid_argument("the dog's prior gives the learner's tasks no probability");
        }
        json probabilities = json::object();
        for (const auto& task : environment->task_hypotheses) {
            probabilities[task] = (by_task.contains(task) ? by_task[task] : 0.0) / total;
        }
        resolved = {{"source", "given"},
                    {"probabilities", std::move(probabilities)},
                    {"language", {{"dog", dog}, {"pretrained", pretrained}, {"command", command}}}};
    } catch (const std::exception& e) {
        // `clicker check` runs the same computation on every language block,
        // so this is unexpected; the participant still trains, on a uniform prior.
        spdlog::error("language prior for participant {} phase {}: {}; using a uniform prior",
                      assignment->participant_id, assignment->phase_index, e.what());
        resolved = {{"source", "uniform"}, {"language", {{"dog", dog}, {"error", e.what()}}}};
    }
    assignment->block["learner"]["task_prior"] = std::move(resolved);
    return assignment;
}

void LanguageGateway::training_finished(const flow::TrainingAssignment& assignment,
                                        const flow::TrainingOutcome& outcome, std::function<void(bool ok)> done)
{
    const json* prior = task_prior_of(assignment.block);
    const bool language_block = prior && prior->contains("language");
    if (!offload_ || !language_block) {
        return learn_and_report(assignment, outcome, std::move(done));
    }
    // The study engine hears the outcome after the dog learned, from there too,
    // so the participant's next block starts from the learned model.
    offload_([this, assignment, outcome, done = std::move(done)]() mutable {
        learn_and_report(assignment, outcome, std::move(done));
    });
}

void LanguageGateway::learn_and_report(const flow::TrainingAssignment& assignment,
                                       const flow::TrainingOutcome& outcome, std::function<void(bool ok)> done)
{
    const json* prior = task_prior_of(assignment.block);
    const auto provenance = prior ? prior->find("language") : json::const_iterator{};
    const bool from_language = prior && provenance != prior->end() && provenance->is_object() &&
                               !provenance->contains("error");
    const auto key = std::make_tuple(assignment.participant_id, assignment.phase_index, assignment.attempt);
    // Held until the model is learned and its row queued, so that a forget()
    // either comes first (nothing is learned) or after the row is queued.
    std::unique_lock lock(mutex_);
    if (done_.contains(assignment.participant_id)) {
        lock.unlock();
        return study_engine_.training_finished(assignment, outcome, std::move(done)); // refused there
    }
    const bool first_time = from_language && learned_.insert(key).second;
    const auto strategy_beliefs = outcome.summary.find("strategy_beliefs");
    if (prior && provenance != prior->end() && provenance->is_object() && strategy_beliefs != outcome.summary.end() &&
        strategy_beliefs->is_object()) {
        carried_[{assignment.participant_id, string_or(*provenance, "dog")}] =
            Carried{*strategy_beliefs, assignment.phase_index, assignment.attempt};
    }
    const auto* environment = resources_.environment(string_or(assignment.block, "environment"));
    const auto beliefs = outcome.summary.find("beliefs");
    if (!first_time || !environment || beliefs == outcome.summary.end() || !beliefs->is_object()) {
        lock.unlock();
        return study_engine_.training_finished(assignment, outcome, std::move(done));
    }
    const std::string dog = string_or(*provenance, "dog");
    const std::string pretrained = string_or(*provenance, "pretrained");
    const std::string command = string_or(*provenance, "command", command_of(assignment.block, *environment));
    // The posterior over every task the start state allows (the learner's
    // hypotheses may be fewer: the others had probability 0).
    std::vector<TaskProbability> posterior;
    for (const auto& grounding : learner::language::task_groundings(environment->layout)) {
        const auto it = beliefs->find(grounding.name);
        posterior.push_back({grounding.name, it != beliefs->end() && it->is_number() ? it->get<double>() : 0.0});
    }
    std::string model;
    try {
        model = dogs_.learn({assignment.participant_id, dog}, pretrained, command, environment->layout, posterior);
    } catch (const std::exception& e) {
        spdlog::error("language model of participant {} dog {}: cannot learn from phase {}: {}",
                      assignment.participant_id, dog, assignment.phase_index, e.what());
        lock.unlock();
        return study_engine_.training_finished(assignment, outcome, std::move(done));
    }
    const bool queued = writer_.submit(
        {[participant = assignment.participant_id, dog, phase = assignment.phase_index, attempt = assignment.attempt,
          command, prior = (*prior)["probabilities"].dump(), post = beliefs->dump(), model = std::move(model),
          at = clock_()](SQLite::Database& db) {
             SQLite::Statement s(db, "INSERT OR IGNORE INTO language_models (participant_id, dog, phase_index, "
                                     "attempt, command, prior, posterior, model, at_us) VALUES (?,?,?,?,?,?,?,?,?)");
             s.bind(1, participant);
             s.bind(2, dog);
             s.bind(3, phase);
             s.bind(4, attempt);
             s.bind(5, command);
             s.bind(6, prior);
             s.bind(7, post);
             s.bind(8, model);
             s.bind(9, at);
             s.exec();
         },
         [](bool ok, const std::string& error) {
             if (!ok) {
                 spdlog::error("language model not stored: {}", error);
             }
         }});
    lock.unlock();
    if (!queued) {
        spdlog::error("language model of participant {} dog {} not stored: the write queue is full",
                      assignment.participant_id, dog);
    }
    // The writer runs jobs in order, so the model is committed no later than the outcome.
    study_engine_.training_finished(assignment, outcome, std::move(done));
}

} // namespace clicker::language
