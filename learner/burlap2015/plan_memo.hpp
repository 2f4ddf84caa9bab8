#pragma once
// What AmdpPlanner::plan writes into a plan cache for one start state,
// remembered for every session of one environment. The 2015 planner is
// deterministic (its result depends on the task and the full start state
// only), so a state planned once need not be searched again; each policy
// still writes the remembered entries into its own cache, in the original
// order, so no session behaves differently. Thread-safe: sessions on
// different strands share a memo. It holds at most one entry list per
// (task, state) of the environment, so it is bounded by the state space.

#include "learner/burlap2015/plan_key.hpp"
#include "learner/burlap2015/subgoal.hpp"
#include "learner/cleanup/layout.hpp"
#include "learner/core/types.hpp"

#include <cstddef>
#include <memory>
#include <mutex>
#include <unordered_map>
#include <utility>
#include <vector>

namespace clicker::learner::burlap2015 {

// The (state key, action) pairs one plan() call wrote, in order.
using PlanEntries = std::vector<std::pair<PlanKey, ActionId>>;

class PlanMemo {
public:
    [[nodiscard]] std::shared_ptr<const PlanEntries> find(const Subgoal& task, const cleanup::Positions& start) const;
    // Keeps the first entries stored for a key (a second planner that raced
    // computed the same ones) and returns what is kept.
    std::shared_ptr<const PlanEntries> insert(const Subgoal& task, const cleanup::Positions& start, PlanEntries entries);
    [[nodiscard]] std::size_t size() const;

private:
    // Task kind, region, block, then the start state with its direction
    // (the search starts from the facing direction too).
    [[nodiscard]] static PlanKey key_of(const Subgoal& task, const cleanup::Positions& start);

    mutable std::mutex mutex_;
    std::unordered_map<PlanKey, std::shared_ptr<const PlanEntries>, PlanKeyHash> entries_;
};

} // namespace clicker::learner::burlap2015
