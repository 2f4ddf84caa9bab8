#include "server/language/dog_models.hpp"

#include <SQLiteCpp/SQLiteCpp.h>

#include <stdexcept>

namespace clicker::language {

using learner::language::LanguageModel;

const char* const unfinished_participant =
    "participant_id NOT IN (SELECT participant_id FROM participants WHERE status NOT IN ('started', 'active'))";

DogModels::DogModels(std::map<std::string, nlohmann::json> pretrained) : pretrained_json_(std::move(pretrained)) {}

const LanguageModel& DogModels::pretrained_locked(const std::string& name)
{
    if (auto it = pretrained_.find(name); it != pretrained_.end()) {
        return it->second;
    }
    const auto it = pretrained_json_.find(name);
    if (it == pretrained_json_.end()) {
        throw std::invalid_argument("the study has no resource called \"" + name + "\" for a pre-trained dog");
    }
    // A pre-trained set runs EM once; every dog that starts from it copies the result.
    return pretrained_.emplace(name, LanguageModel::deserialise(it->second.dump())).first->second;
}

LanguageModel DogModels::model_locked(const DogKey& dog, const std::string& pretrained)
{
    if (auto it = dogs_.find(dog); it != dogs_.end()) {
        return LanguageModel::deserialise(inflate_text(it->second));
    }
    // A dog that has not learned yet is not kept: it is the start model.
    return pretrained.empty() ? LanguageModel{} : pretrained_locked(pretrained);
}

std::vector<learner::language::TaskProbability> DogModels::prior(const DogKey& dog, const std::string& pretrained,
                                                                 const std::string& command,
                                                                 const learner::cleanup::Layout& start)
{
    std::scoped_lock lock(mutex_);
    return model_locked(dog, pretrained).prior(command, start);
}

std::string DogModels::learn(const DogKey& dog, const std::string& pretrained, const std::string& command,
                             const learner::cleanup::Layout& start,
                             const std::vector<learner::language::TaskProbability>& posterior)
{
    std::scoped_lock lock(mutex_);
    auto model = model_locked(dog, pretrained);
    model.learn(command, start, posterior);
    std::string text = model.serialise();
    dogs_.insert_or_assign(dog, deflate_text(text));
    return text;
}

void DogModels::forget(const std::string& participant_id)
{
    std::scoped_lock lock(mutex_);
    const auto first = dogs_.lower_bound(DogKey{participant_id, ""});
    auto last = first;
    while (last != dogs_.end() && last->first.participant_id == participant_id) {
        ++last;
    }
    dogs_.erase(first, last);
}

std::size_t DogModels::size()
{
    std::scoped_lock lock(mutex_);
    return dogs_.size();
}

void DogModels::restore(SQLite::Database& db)
{
    // The last block of each dog holds its current model. Finished
    // participants train no more: their dogs stay in the database only.
    SQLite::Statement s(db, "SELECT participant_id, dog, model FROM language_models AS m WHERE at_us = "
                            "(SELECT MAX(at_us) FROM language_models WHERE participant_id = m.participant_id AND "
                            "dog = m.dog) AND " +
                                std::string(unfinished_participant) +
                                " ORDER BY participant_id, dog, phase_index DESC, attempt DESC");
    std::scoped_lock lock(mutex_);
    while (s.executeStep()) {
        DogKey key{s.getColumn(0).getString(), s.getColumn(1).getString()};
        if (!dogs_.contains(key)) {
            std::string text = s.getColumn(2).getString();
            (void)LanguageModel::deserialise(text); // a stored model that does not read stops the start, as before
            dogs_.emplace(std::move(key), deflate_text(text));
        }
    }
}

} // namespace clicker::language
