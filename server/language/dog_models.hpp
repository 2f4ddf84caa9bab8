#pragma once
// Every participant's dogs and their command-language models (LAMBDAS, RSS
// 2015, section 3): a dog starts fresh or from a study's pre-trained model,
// gives the task prior for a command in a state, and learns from the task
// posterior each of its blocks ended with. In memory behind one mutex; the
// caller stores each learned model (see LanguageGateway) and `restore`
// reads the latest one per dog back at start-up, so a restart keeps them.
// Between its blocks a dog is kept as its serialised text (what is stored),
// deflated: a tenth to a fifteenth of the model's size in memory, where
// every participant's dogs wait out their other phases; each use reads it
// back exactly.

#include "learner/cleanup/layout.hpp"
#include "learner/language/language_model.hpp"
#include "server/language/deflated_text.hpp"

#include <nlohmann/json.hpp>

#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace SQLite {
class Database;
}

namespace clicker::language {

// One dog of one participant. Where a dog starts is the block's
// `pretrained`: empty for a fresh model, else the study resource of that
// name (LanguageModel::deserialise format).
struct DogKey {
    std::string participant_id;
    std::string dog;
    auto operator<=>(const DogKey&) const = default;
};

// A SQL condition on `participant_id`: the participant's flow has not ended
// (rows of a participant the table does not know count as unfinished).
extern const char* const unfinished_participant;

class DogModels {
public:
    // `pretrained` maps resource names to their JSON (the study's data files).
    explicit DogModels(std::map<std::string, nlohmann::json> pretrained = {});

    // P(task | command, start) from the dog's current model, by task name.
    // Throws std::invalid_argument for an unknown pretrained resource or a
    // state the task model cannot read.
    [[nodiscard]] std::vector<learner::language::TaskProbability> prior(const DogKey& dog, const std::string& pretrained,
                                                                         const std::string& command,
                                                                         const learner::cleanup::Layout& start);

    // Learns from one block; returns the model after learning, serialised.
    // Throws std::invalid_argument (model unchanged) for a posterior over
    // other tasks than the start state's.
    std::string learn(const DogKey& dog, const std::string& pretrained, const std::string& command,
                      const learner::cleanup::Layout& start,
                      const std::vector<learner::language::TaskProbability>& posterior);

    // Drops the models of the participant's dogs: their flow has ended, and
    // their models are stored (language_models), so memory holds only the
    // dogs of participants who may still train.
    void forget(const std::string& participant_id);

    // Reads the latest stored model of every dog whose participant's flow has
    // not ended (language_models table).
    void restore(SQLite::Database& db);

    // Dogs whose learned models are in memory now.
    [[nodiscard]] std::size_t size();

private:
    [[nodiscard]] learner::language::LanguageModel model_locked(const DogKey& dog, const std::string& pretrained);
    const learner::language::LanguageModel& pretrained_locked(const std::string& name);

    std::mutex mutex_;
    std::map<std::string, nlohmann::json> pretrained_json_;
    std::map<std::string, learner::language::LanguageModel> pretrained_;
    std::map<DogKey, DeflatedText> dogs_; // LanguageModel::serialise text
};

} // namespace clicker::language
