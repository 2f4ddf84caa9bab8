#pragma once
// The judge of each block a simulated human trains: one CleanupJudge per
// (environment, target task), over the plans the sessions share; one
// ChaseJudge; one SokobanJudge on the maze every Sokoban session plays. The
// constructor computes every Cleanup environment's plans first (blocking,
// before virtual time starts), so later lookups never wait.

#include "server/simulate/block_judge.hpp"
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

    // The judge for a resolved block (its domain; for Cleanup its
    // environment and target task), or null for a block a simulated human
    // cannot judge (an unknown domain or environment).
    [[nodiscard]] std::shared_ptr<const BlockJudge> for_block(const nlohmann::json& block);

private:
    training::PlanCache& plans_;
    const study::StudyResources& resources_;
    std::mutex mutex_;
    std::map<std::string, std::shared_ptr<const CleanupJudge>> judges_;
    std::shared_ptr<const BlockJudge> chase_;
    std::shared_ptr<const BlockJudge> sokoban_; // made on first use
};

} // namespace clicker::simulate
