#pragma once
// Puts the dog's command-language model between the study engine and live
// training (issue 8). A block whose learner asks for
// `"task_prior": {"source": "language", "dog": NAME}` gets, when it is
// assigned, the prior P(task | command, start state) from that participant's
// dog NAME, written into the block as `"source": "given"` with the dog named
// under "language" (so the stored block shows where the prior came from).
// When the block ends, the dog learns from the task posterior it ended with,
// and the prior, the posterior and the model after learning are stored
// (language_models) before the study engine hears the outcome.
//
// It also carries a dog's strategy prior (`"strategy_prior": "carry"`): a
// block of the dog gets, as its strategies' priors, the strategy posterior
// the dog ended its previous block with (the block summary's
// strategy_beliefs), written into the block with `strategy_prior_from`; the
// dog's first block keeps the block's own priors. The 2015 agent did the same
// across the episodes of a session (fixtures README, "Priors").
//
// It decorates the study engine's TrainingGateway, so neither the flow nor
// the session knows language models exist.

#include "server/flow/training_gateway.hpp"
#include "server/language/dog_models.hpp"
#include "server/study/study_resources.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <tuple>

namespace SQLite {
class Database;
}

namespace clicker::storage {
class Writer;
}

namespace clicker::language {

class LanguageGateway final : public flow::TrainingGateway {
public:
    using Clock = std::function<std::int64_t()>; // microseconds since the Unix epoch

    LanguageGateway(flow::TrainingGateway& study_engine, const study::StudyResources& resources,
                    storage::Writer& writer, Clock clock = {});

    // Reads the latest model of every dog of an unfinished participant and
    // the blocks they learned from (before serving; blocking is fine then).
    void restore(SQLite::Database& db);

    // The participant's flow ended or they were withdrawn
    // (FlowEngine::on_participant_done): their dogs' models and carried
    // posteriors leave memory (they are stored), so the models in memory are
    // those of participants who may still train. Only their id is kept (a few
    // dozen bytes each), so that a report arriving later (a block ended after
    // a timeout released them, or while a withdrawal ran) is passed on to the
    // study engine without learning or storing anything.
    void forget(const std::string& participant_id);
    // Where a block's learning and a language block's prior run (each takes
    // up to a few milliseconds): clicker serve hands them to a thread of its
    // own, off the I/O threads, and
    // sends `forget` and a withdrawal's delete through the same queue, so they
    // come after any learning already waiting there; by default (simulation,
    // tests) it runs in place. Set before serving.
    using Offload = std::function<void(std::function<void()>)>;
    void offload_to(Offload offload) { offload_ = std::move(offload); }

    // Dogs whose learned models are in memory now.
    [[nodiscard]] std::size_t dogs_in_memory() { return dogs_.size(); }

    std::optional<flow::TrainingAssignment> current_training(std::string_view participant_token) override;
    // A language block's prior is computed where learning runs (offload_to);
    // any other assignment is answered in place.
    void current_training_then(std::string_view participant_token, AssignmentFn then) override;
    void training_finished(const flow::TrainingAssignment& assignment, const flow::TrainingOutcome& outcome,
                           std::function<void(bool ok)> done) override;

private:
    // The assignment with its language prior resolved, if it asks for one.
    std::optional<flow::TrainingAssignment> with_language_prior(std::optional<flow::TrainingAssignment> assignment);
    void learn_and_report(const flow::TrainingAssignment& assignment, const flow::TrainingOutcome& outcome,
                          std::function<void(bool ok)> done);

    flow::TrainingGateway& study_engine_;
    const study::StudyResources& resources_;
    storage::Writer& writer_;
    Clock clock_;
    DogModels dogs_;
    Offload offload_;
    std::mutex mutex_;
    std::set<std::tuple<std::string, int, int>> learned_; // (participant, phase, attempt) already learned from
    std::set<std::string, std::less<>> done_;              // participants forgotten: nothing more is learned
    struct Carried {
        nlohmann::json beliefs; // {strategy: probability}
        int phase_index = 0;
        int attempt = 0;
    };
    std::map<std::pair<std::string, std::string>, Carried> carried_; // (participant, dog) -> its last block's posterior
};

} // namespace clicker::language
