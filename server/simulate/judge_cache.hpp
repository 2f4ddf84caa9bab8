#pragma once
// One CleanupJudge per (environment, target task), over the plans the
// sessions share. The constructor computes every environment's plans first
// (blocking, before virtual time starts), so later lookups never wait.

#include "server/simulate/cleanup_judge.hpp"
#include "server/study/study_resources.hpp"
#include "server/training/plan_cache.hpp"

#include <nlohmann/json.hpp>

#include <map>
#include <memory>
#include <mutex>
#include <string>

namespace clicker::simulate {

class JudgeCache {
public:
    // Throws std::runtime_error if an environment cannot be planned.
    JudgeCache(training::PlanCache& plans, const study::StudyResources& resources);

    // The judge for a resolved block (its environment and target task), or
    // null for a block a simulated human cannot judge (another domain).
    [[nodiscard]] std::shared_ptr<const CleanupJudge> for_block(const nlohmann::json& block);

private:
    training::PlanCache& plans_;
    const study::StudyResources& resources_;
    std::mutex mutex_;
    std::map<std::string, std::shared_ptr<const CleanupJudge>> judges_;
};

} // namespace clicker::simulate
