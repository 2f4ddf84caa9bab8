#include "server/phases/block_check.hpp"

#include "learner/cleanup/cleanup_world.hpp"
#include "server/language/language_check.hpp"

#include <algorithm>

namespace clicker::phases {

using training::BlockSpec;
using training::Domain;
using training::LearnerKind;

std::vector<study::StudyError> check_runnable(const BlockSpec& spec, const std::string& json_path,
                                              const study::StudyResources& resources)
{
    std::vector<study::StudyError> errors;
    auto fail = [&](const std::string& key, std::string message) {
        errors.push_back({json_path + "/" + key, std::move(message)});
    };
    // Which learners each domain's live agent runs (server/training/*_agent).
    const auto kind = spec.learner.kind;
    if (spec.domain == Domain::chase) {
        const bool runs = kind == LearnerKind::contextual_sabl || kind == LearnerKind::isabl || kind == LearnerKind::m0 ||
                          kind == LearnerKind::m_plus0 || kind == LearnerKind::tamer || kind == LearnerKind::coach;
        if (!runs) {
            fail("learner/type", std::string("the chase task runs contextual_sabl, isabl, m0, m+0, tamer or coach, not ") +
                                     training::learner_kind_name(kind));
        }
        if (kind == LearnerKind::contextual_sabl && spec.learner.strategies.size() != 1) {
            fail("learner/strategies", "contextual_sabl knows the trainer's strategy: give exactly one "
                                       "{name, mu_plus, mu_minus, epsilon, prior}");
        }
        if (kind == LearnerKind::isabl && !spec.learner.strategies.empty() &&
            !(spec.learner.strategies[0].epsilon > 0.0)) {
            fail("learner/strategies/0/epsilon", "isabl needs a trainer error rate above 0");
        }
        return errors;
    }
    if (spec.domain == Domain::sokoban) {
        if (kind != LearnerKind::q_sfra && kind != LearnerKind::q_sfaa) {
            fail("learner/type", std::string("a Sokoban block runs q_sfra or q_sfaa, not ") +
                                     training::learner_kind_name(kind));
        }
        return errors;
    }
    if (kind != LearnerKind::goal_sabl && kind != LearnerKind::scripted) {
        fail("learner/type", std::string("live sessions do not run the ") + training::learner_kind_name(kind) +
                                 " learner in Cleanup; use \"goal_sabl\" or \"scripted\"");
    }
    const auto* env = resources.environment(spec.environment);
    if (!env) {
        std::string known;
        for (const auto& e : resources.environments) {
            known += (known.empty() ? "\"" : ", \"") + e.command + "\"";
        }
        fail("environment", "no environment is called \"" + spec.environment + "\"; the study's environments are " +
                                (known.empty() ? std::string("none") : known));
        return errors;
    }
    const auto& tasks = env->task_hypotheses;
    const auto has_task = [&](const std::string& t) { return std::find(tasks.begin(), tasks.end(), t) != tasks.end(); };
    if (spec.learner.kind == LearnerKind::goal_sabl && tasks.empty()) {
        fail("environment", "the environment lists no task_hypotheses for the learner");
    }
    const std::string target = spec.target_task.empty() ? env->true_task : spec.target_task;
    if ((spec.stop.learned || spec.verification) && target.empty()) {
        fail("target_task", "missing; the environment has no true task and the stop or pass rule needs one");
    } else if (!spec.target_task.empty() && spec.learner.kind == LearnerKind::goal_sabl && !has_task(spec.target_task)) {
        fail("target_task", "\"" + spec.target_task + "\" is not one of the environment's task_hypotheses");
    }
    for (const auto& [task, p] : spec.learner.task_prior_probabilities) {
        if (!has_task(task)) {
            fail("learner/task_prior/probabilities/" + task, "not one of the environment's task_hypotheses");
        }
    }
    if (spec.learner.task_prior == training::TaskPriorSource::given &&
        spec.learner.task_prior_probabilities.size() != tasks.size()) {
        fail("learner/task_prior/probabilities", "needs one probability for each of the environment's " +
                                                     std::to_string(tasks.size()) + " task_hypotheses");
    }
    if (spec.learner.task_prior == training::TaskPriorSource::language) {
        if (spec.learner.kind != LearnerKind::goal_sabl) {
            fail("learner/task_prior/source", "a language prior needs the goal_sabl learner");
        } else {
            auto language = language::check_language_prior(spec, *env, resources, json_path);
            errors.insert(errors.end(), language.begin(), language.end());
        }
    }
    for (std::size_t i = 0; i < spec.learner.script.size(); ++i) {
        if (!learner::cleanup::parse_action(spec.learner.script[i])) {
            fail("learner/script/" + std::to_string(i),
                 "\"" + spec.learner.script[i] + "\" is not a Cleanup action (north, south, east, west, pull, noop)");
        }
    }
    return errors;
}

std::vector<study::StudyError> check_block(const nlohmann::json& block, const std::string& json_path,
                                           const study::StudyResources& resources)
{
    auto parsed = training::parse_block(block, json_path);
    if (!parsed.spec) {
        return std::move(parsed.errors);
    }
    return check_runnable(*parsed.spec, json_path, resources);
}

} // namespace clicker::phases
