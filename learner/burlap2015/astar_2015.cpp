#include "learner/burlap2015/astar_2015.hpp"

#include "learner/burlap2015/hash_indexed_heap.hpp"
#include "learner/burlap2015/plan_key.hpp"

#include <optional>
#include <stdexcept>
#include <unordered_map>

namespace clicker::learner::burlap2015 {

namespace {

struct Node {
    cleanup::Positions state;
    PlanKey key;
    std::optional<std::size_t> parent;
    ActionId action = 0; // the action that generated this node from parent
    double priority = 0.0;
};

} // namespace

Segment astar_segment(const cleanup::CleanupWorld& world, const cleanup::Positions& start, const Subgoal& goal)
{
    constexpr double step_reward = -1.0; // UniformCostRF

    std::vector<Node> nodes;
    HashIndexedHeap<PlanKey, PlanKeyHash> open;
    std::unordered_map<PlanKey, std::size_t, PlanKeyHash> closed; // key -> last expanded node
    std::unordered_map<PlanKey, double, PlanKeyHash> cumulated;   // key -> g at its last insert/update

    nodes.push_back(Node{start, plan_key(start), std::nullopt, 0, heuristic(world, goal, start)});
    cumulated[nodes[0].key] = 0.0;
    open.insert({nodes[0].key, nodes[0].priority, 0});

    std::optional<std::size_t> goal_node;
    while (!open.empty()) {
        const std::size_t n = open.poll().payload;
        closed[nodes[n].key] = n;
        if (satisfied(world, goal, nodes[n].state)) {
            goal_node = n;
            break;
        }
        const double parent_g = cumulated.at(nodes[n].key);
        for (const ActionId a : world.applicable_actions(nodes[n].state)) {
            cleanup::Positions next = world.apply(nodes[n].state, a);
            PlanKey key = plan_key(next);
            const double g = parent_g + step_reward;
            const double f = g + heuristic(world, goal, next);

            const auto c = closed.find(key);
            if (c != closed.end() && f <= nodes[c->second].priority) {
                continue; // a worse path to an expanded node
            }
            if (const auto* in_open = open.find(key)) {
                if (f > in_open->priority) {
                    Node& old = nodes[in_open->payload];
                    old.parent = n;
                    old.action = a;
                    old.priority = f;
                    open.update(key, f, in_open->payload);
                    cumulated[key] = g;
                }
                continue;
            }
            const std::size_t id = nodes.size();
            nodes.push_back(Node{std::move(next), key, n, a, f});
            open.insert({key, f, id});
            cumulated[key] = g;
        }
    }
    if (!goal_node) {
        throw std::runtime_error("burlap2015 A*: the subgoal is unreachable");
    }

    // encodePlanIntoPolicy: from the goal back, the first write for a key wins.
    std::unordered_map<PlanKey, ActionId, PlanKeyHash> policy;
    for (std::size_t cur = *goal_node; nodes[cur].parent;) {
        const std::size_t parent = *nodes[cur].parent;
        policy.emplace(nodes[parent].key, nodes[cur].action);
        cur = parent;
    }

    // SDPlannerPolicy.evaluateBehavior from the start until the subgoal holds.
    Segment seg;
    cleanup::Positions s = start;
    while (!satisfied(world, goal, s)) {
        const auto it = policy.find(plan_key(s));
        if (it == policy.end() || seg.actions.size() > nodes.size()) {
            throw std::runtime_error("burlap2015 A*: the plan does not lead to the subgoal");
        }
        seg.states.push_back(s);
        seg.actions.push_back(it->second);
        s = world.apply(s, it->second);
    }
    seg.end = std::move(s);
    return seg;
}

} // namespace clicker::learner::burlap2015
