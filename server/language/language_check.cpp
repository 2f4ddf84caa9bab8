#include "server/language/language_check.hpp"

#include "learner/language/language_model.hpp"

#include <exception>

namespace clicker::language {

using learner::language::LanguageModel;

std::vector<study::StudyError> check_language_prior(const training::BlockSpec& spec,
                                                    const learner::cleanup::Environment& environment,
                                                    const study::StudyResources& resources,
                                                    const std::string& json_path)
{
    std::vector<study::StudyError> errors;
    const std::string here = json_path + "/learner/task_prior";
    LanguageModel model;
    if (!spec.learner.language_pretrained.empty()) {
        const auto it = resources.data_files.find(spec.learner.language_pretrained);
        if (it == resources.data_files.end()) {
            errors.push_back({here + "/pretrained", "\"" + spec.learner.language_pretrained +
                                                        "\" is not one of the study's \"resources\""});
            return errors;
        }
        try {
            model = LanguageModel::deserialise(it->second.dump());
        } catch (const std::exception& e) {
            errors.push_back({here + "/pretrained", std::string("not a language model or training set: ") + e.what()});
            return errors;
        }
    }
    try {
        const auto prior = model.prior(spec.command.empty() ? environment.command : spec.command, environment.layout);
        double covered = 0.0;
        for (const auto& t : prior) {
            for (const auto& task : environment.task_hypotheses) {
                covered += t.task == task ? t.probability : 0.0;
            }
        }
        if (!(covered > 0.0)) {
            errors.push_back({here, "the language model gives none of the environment's task_hypotheses a probability"});
        }
    } catch (const std::exception& e) {
        errors.push_back({here, std::string("the language model cannot read this environment: ") + e.what()});
    }
    return errors;
}

} // namespace clicker::language
