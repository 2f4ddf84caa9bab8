#pragma once
// The 2015 study's task planner (generalResearch SokoAMDPPlanner) behind
// DDPlannerPolicy: a BFS over regions chooses the route, each abstract step
// becomes one A* segment (astar_2015), and every (state, action) of the
// resulting trajectory is written into a plan cache keyed by plan_key(),
// later entries overwriting earlier ones. The policy answers from the cache
// and replans from a state only when it is missing.

#include "learner/burlap2015/plan_key.hpp"
#include "learner/burlap2015/plan_memo.hpp"
#include "learner/burlap2015/region_graph.hpp"
#include "learner/burlap2015/subgoal.hpp"
#include "learner/cleanup/cleanup_world.hpp"

#include <memory>
#include <optional>
#include <unordered_map>

namespace clicker::learner::burlap2015 {

class PlanCache {
public:
    [[nodiscard]] std::optional<ActionId> find(const cleanup::Positions& s) const;
    void put(const cleanup::Positions& s, ActionId a) { entries_[plan_key(s)] = a; }
    void put(const PlanKey& k, ActionId a) { entries_[k] = a; }
    [[nodiscard]] std::size_t size() const noexcept { return entries_.size(); }

private:
    std::unordered_map<PlanKey, ActionId, PlanKeyHash> entries_;
};

class AmdpPlanner {
public:
    // `planning_world` must allow pull and not noop (the planner's domain had
    // no noop). `task` is agent_in_room or block_in_room. Throws
    // std::invalid_argument otherwise or for indices out of range. A memo,
    // if given, must belong to this planning world; plans are then searched
    // once per (task, start state) for everyone who shares it.
    AmdpPlanner(std::shared_ptr<const cleanup::CleanupWorld> planning_world, Subgoal task,
                std::shared_ptr<PlanMemo> memo = nullptr);

    [[nodiscard]] const Subgoal& task() const noexcept { return task_; }
    [[nodiscard]] const cleanup::CleanupWorld& world() const noexcept { return *world_; }

    // SokoAMDPPlanner.planFromState: plans from s and writes the plan into cache.
    void plan(const cleanup::Positions& s, PlanCache& cache) const;

    // DDPlannerPolicy: the cached action, planning from s first on a miss.
    // nullopt only if s is not on its own plan (the task already holds in s).
    [[nodiscard]] std::optional<ActionId> action(const cleanup::Positions& s, PlanCache& cache) const;

private:
    // What plan(s) writes into a cache, in order.
    [[nodiscard]] PlanEntries search(const cleanup::Positions& s) const;
    // Follows route regions with agent (or block) subgoals, appending to out.
    cleanup::Positions decompose(cleanup::Positions cur, const std::vector<Region>& route, bool move_agent,
                                 PlanEntries& out) const;

    std::shared_ptr<const cleanup::CleanupWorld> world_;
    std::shared_ptr<PlanMemo> memo_;
    RegionGraph graph_;
    Subgoal task_;
};

} // namespace clicker::learner::burlap2015
