#include "server/simulate/judge_cache.hpp"

#include "learner/sokoban/raza_layout.hpp"
#include "server/simulate/chase_judge.hpp"
#include "server/simulate/sokoban_judge.hpp"

#include <future>
#include <stdexcept>

namespace clicker::simulate {

namespace {

std::shared_ptr<const learner::planning::EnvironmentPlans> plans_now(training::PlanCache& cache,
                                                                     const learner::cleanup::Environment& env)
{
    std::promise<std::shared_ptr<const learner::planning::EnvironmentPlans>> ready;
    auto future = ready.get_future();
    cache.get(env, env.task_hypotheses, [&ready](auto plans, std::string error) {
        if (!error.empty() || !plans) {
            ready.set_exception(std::make_exception_ptr(std::runtime_error(error)));
        } else {
            ready.set_value(std::move(plans));
        }
    });
    return future.get();
}

} // namespace

JudgeCache::JudgeCache(training::PlanCache& plans, const study::StudyResources& resources)
    : plans_(plans), resources_(resources), chase_(std::make_shared<const ChaseJudge>())
{
    for (const auto& env : resources_.environments) {
        if (env.task_hypotheses.empty()) {
            continue;
        }
        try {
            (void)plans_now(plans_, env);
        } catch (const std::exception& e) {
            throw std::runtime_error("environment \"" + env.command + "\" cannot be planned: " + e.what());
        }
    }
}

std::shared_ptr<const BlockJudge> JudgeCache::for_block(const nlohmann::json& block)
{
    const std::string domain = block.is_object() ? block.value("domain", "") : std::string();
    if (domain == "chase") {
        return chase_;
    }
    if (domain == "sokoban") {
        const std::lock_guard lock(mutex_);
        if (!sokoban_) {
            // The maze of training::SokobanAgent: every Sokoban block plays it.
            sokoban_ = std::make_shared<const SokobanJudge>(
                std::make_shared<const learner::sokoban::World>(learner::sokoban::raza_layout()));
        }
        return sokoban_;
    }
    if (domain != "cleanup") {
        return nullptr;
    }
    const auto* env = resources_.environment(block.value("environment", ""));
    if (!env || env->task_hypotheses.empty()) {
        return nullptr;
    }
    const std::string target = block.value("target_task", env->true_task);
    const std::string key = env->command + "\n" + target;
    const std::lock_guard lock(mutex_);
    if (const auto it = judges_.find(key); it != judges_.end()) {
        return it->second;
    }
    try {
        auto judge = std::make_shared<const CleanupJudge>(plans_now(plans_, *env), target);
        judges_.emplace(key, judge);
        return judge;
    } catch (const std::exception&) {
        return nullptr;
    }
}

} // namespace clicker::simulate
