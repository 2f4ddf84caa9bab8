#include "server/language/language_gateway.hpp"

#include "learner/language/task_model.hpp"
#include "server/clock/wall_clock.hpp"
#include "server/storage/writer.hpp"

#include <SQLiteCpp/SQLiteCpp.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <map>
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
    SQLite::Statement s(db, "SELECT participant_id, phase_index, attempt FROM language_models");
    std::scoped_lock lock(mutex_);
    while (s.executeStep()) {
        learned_.emplace(s.getColumn(0).getString(), s.getColumn(1).getInt(), s.getColumn(2).getInt());
    }
}

std::optional<flow::TrainingAssignment> LanguageGateway::current_training(std::string_view participant_token)
{
    auto assignment = study_engine_.current_training(participant_token);
    if (!assignment) {
        return assignment;
    }
    const json* prior = task_prior_of(assignment->block);
    if (!prior || string_or(*prior, "source") != "language") {
        return assignment;
    }
    const std::string dog = string_or(*prior, "dog");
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
    const auto provenance = prior ? prior->find("language") : json::const_iterator{};
    const bool from_language = prior && provenance != prior->end() && provenance->is_object() &&
                               !provenance->contains("error");
    const auto key = std::make_tuple(assignment.participant_id, assignment.phase_index, assignment.attempt);
    bool first_time = false;
    if (from_language) {
        std::scoped_lock lock(mutex_);
        first_time = learned_.insert(key).second;
    }
    const auto* environment = resources_.environment(string_or(assignment.block, "environment"));
    const auto beliefs = outcome.summary.find("beliefs");
    if (!first_time || !environment || beliefs == outcome.summary.end() || !beliefs->is_object()) {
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
    if (!queued) {
        spdlog::error("language model of participant {} dog {} not stored: the write queue is full",
                      assignment.participant_id, dog);
    }
    // The writer runs jobs in order, so the model is committed no later than the outcome.
    study_engine_.training_finished(assignment, outcome, std::move(done));
}

} // namespace clicker::language
