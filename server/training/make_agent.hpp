#pragma once
// Builds the agent a block names, for its domain.

#include "learner/burlap2015/plan_memo.hpp"
#include "learner/cleanup/layout_json.hpp"
#include "learner/planning/environment_plans.hpp"
#include "server/training/agent.hpp"
#include "server/training/block_spec.hpp"

#include <cstdint>
#include <memory>

namespace clicker::training {

// `environment` and `plans` are used by Cleanup blocks only (plans for
// goal_sabl, covering environment->task_hypotheses in order; `memo`, if
// given, is the environment's shared burlap-2015 memo). Throws
// std::invalid_argument for a block that cannot run (check_block reports
// those first).
[[nodiscard]] std::unique_ptr<Agent> make_agent(const BlockSpec& spec, const learner::cleanup::Environment* environment,
                                                std::shared_ptr<const learner::planning::EnvironmentPlans> plans,
                                                std::uint64_t seed,
                                                std::shared_ptr<learner::burlap2015::PlanMemo> memo = nullptr);

} // namespace clicker::training
