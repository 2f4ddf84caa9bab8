#include "learner/burlap2015/amdp_planner.hpp"

#include "learner/burlap2015/astar_2015.hpp"

#include <stdexcept>

namespace clicker::learner::burlap2015 {

std::optional<ActionId> PlanCache::find(const cleanup::Positions& s) const
{
    const auto it = entries_.find(plan_key(s));
    if (it == entries_.end()) {
        return std::nullopt;
    }
    return it->second;
}

namespace {

const cleanup::CleanupWorld& checked(const std::shared_ptr<const cleanup::CleanupWorld>& w)
{
    if (!w) {
        throw std::invalid_argument("AmdpPlanner: null world");
    }
    if (!w->options().pull_enabled || w->options().noop_enabled) {
        throw std::invalid_argument("AmdpPlanner: the planning world needs pull and no noop");
    }
    return *w;
}

} // namespace

AmdpPlanner::AmdpPlanner(std::shared_ptr<const cleanup::CleanupWorld> planning_world, Subgoal task,
                         std::shared_ptr<PlanMemo> memo)
    : world_(std::move(planning_world)), memo_(std::move(memo)), graph_(checked(world_)), task_(task)
{
    const bool is_block = task_.kind == Subgoal::Kind::block_in_room;
    if (task_.kind != Subgoal::Kind::agent_in_room && !is_block) {
        throw std::invalid_argument("AmdpPlanner: a task is agent_in_room or block_in_room");
    }
    if (task_.region >= world_->num_rooms() || (is_block && task_.block >= world_->num_blocks())) {
        throw std::invalid_argument("AmdpPlanner: task index out of range");
    }
}

cleanup::Positions AmdpPlanner::decompose(cleanup::Positions cur, const std::vector<Region>& route,
                                          bool move_agent, PlanEntries& out) const
{
    for (const Region& r : route) {
        Subgoal sub;
        sub.region = r.index;
        sub.block = task_.block;
        if (move_agent) {
            sub.kind = r.is_door ? Subgoal::Kind::agent_in_door : Subgoal::Kind::agent_in_room;
        } else {
            sub.kind = r.is_door ? Subgoal::Kind::block_in_door : Subgoal::Kind::block_in_room;
        }
        Segment seg = astar_segment(*world_, cur, sub);
        for (std::size_t i = 0; i < seg.actions.size(); ++i) {
            out.emplace_back(plan_key(seg.states[i]), seg.actions[i]);
        }
        cur = std::move(seg.end);
    }
    return cur;
}

void AmdpPlanner::plan(const cleanup::Positions& s, PlanCache& cache) const
{
    std::shared_ptr<const PlanEntries> entries = memo_ ? memo_->find(task_, s) : nullptr;
    if (!entries) {
        entries = memo_ ? memo_->insert(task_, s, search(s)) : std::make_shared<const PlanEntries>(search(s));
    }
    // Later entries overwrite earlier ones, as the study's cache did.
    for (const auto& [key, a] : *entries) {
        cache.put(key, a);
    }
}

PlanEntries AmdpPlanner::search(const cleanup::Positions& s) const
{
    PlanEntries out;
    const Region goal{false, task_.region};
    if (task_.kind == Subgoal::Kind::agent_in_room) {
        decompose(s, graph_.route(graph_.region_of(s.agent_x, s.agent_y), goal), true, out);
        return out;
    }
    // First bring the agent to the block's region, then move the block.
    const Region block_region = graph_.region_of(s.block_x[task_.block], s.block_y[task_.block]);
    const cleanup::Positions at_block =
        decompose(s, graph_.route(graph_.region_of(s.agent_x, s.agent_y), block_region), true, out);
    decompose(at_block, graph_.route(graph_.region_of(at_block.agent_x, at_block.agent_y), goal), false, out);
    return out;
}

std::optional<ActionId> AmdpPlanner::action(const cleanup::Positions& s, PlanCache& cache) const
{
    if (const auto hit = cache.find(s)) {
        return hit;
    }
    plan(s, cache);
    return cache.find(s);
}

} // namespace clicker::learner::burlap2015
