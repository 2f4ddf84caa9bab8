#include "learner/burlap2015/amdp_planner.hpp"
#include "learner/burlap2015/astar_2015.hpp"
#include "learner/burlap2015/burlap2015_task_policy.hpp"
#include "learner/burlap2015/region_graph.hpp"
#include "learner/burlap2015/subgoal.hpp"
#include "learner/cleanup/ascii_map.hpp"
#include "learner/cleanup/goal_task.hpp"
#include "learner/cleanup/state_space.hpp"

#include <gtest/gtest.h>

#include <deque>
#include <memory>
#include <optional>
#include <vector>

using namespace clicker::learner;
using namespace clicker::learner::burlap2015;
using cleanup::Action;
using cleanup::id;

namespace {

// Two rooms joined by two doors: door0 at (2,4) and door1 at (6,4). The agent
// stands right under door1.
cleanup::Layout two_door_map()
{
    return cleanup::layout_from_ascii({"#########",  // 8
                                       "#mmmmmmm#",  // 7
                                       "#mmmmmmm#",  // 6
                                       "#mmmmmmm#",  // 5
                                       "##+###+##",  // 4
                                       "#rrrrrAr#",  // 3
                                       "#rrrrrrr#",  // 2
                                       "#rrrrrrr#",  // 1
                                       "#########"}, // 0
                                      "rm");
}

// The "Move the blue chair to the purple room" layout in the state of step 1
// of session 15549904ce1da6_1: agent (4,2), chair (4,1).
cleanup::Layout chair_map()
{
    return cleanup::layout_from_ascii({"#########",  // 10
                                       "#mmmmmmm#",  // 9
                                       "#mmmmmmm#",  // 8
                                       "#mmmmmmm#",  // 7
                                       "##+###+##",  // 6
                                       "#ggg#bbb#",  // 5
                                       "#ggg#bbb#",  // 4
                                       "##+###+##",  // 3
                                       "#rrrArrr#",  // 2
                                       "#rrr0rrr#",  // 1
                                       "#########"}, // 0
                                      "rgbm");
}

struct PlannerFixture {
    std::shared_ptr<const cleanup::StateSpace> space;
    std::shared_ptr<const cleanup::CleanupWorld> planner_world;
};

PlannerFixture make(const cleanup::Layout& layout)
{
    PlannerFixture f;
    f.space = std::make_shared<const cleanup::StateSpace>(cleanup::CleanupWorld(layout));
    f.planner_world = planning_world(f.space->world());
    return f;
}

// Exact shortest number of steps from s to the task's goal (BFS, no noop).
std::optional<int> exact_steps(const cleanup::StateSpace& space, StateId s, const cleanup::GoalTask& task)
{
    std::vector<int> dist(space.size(), -1);
    std::deque<StateId> queue{s};
    dist[s] = 0;
    while (!queue.empty()) {
        const StateId cur = queue.front();
        queue.pop_front();
        if (task.satisfied(space.world(), space.positions(cur))) {
            return dist[cur];
        }
        for (ActionId a = 0; a < id(Action::noop); ++a) {
            const StateId n = space.next(cur, a);
            if (n != cleanup::StateSpace::none && dist[n] < 0) {
                dist[n] = dist[cur] + 1;
                queue.push_back(n);
            }
        }
    }
    return std::nullopt;
}

} // namespace

TEST(Burlap2015Heuristic, RectangleDistanceCountsTheEdgeCells)
{
    const cleanup::Rect door{2, 2, 4, 4};
    EXPECT_EQ(rect_distance(6, 2, door, 0), 4 + 2);
    EXPECT_EQ(rect_distance(2, 4, door, 0), 0);
    // With delta 1 a cell on the door itself is 2 away (x <= left and y <= bottom).
    EXPECT_EQ(rect_distance(2, 4, door, 1), 2);
    const cleanup::Rect room{4, 8, 3, 6};
    EXPECT_EQ(rect_distance(4, 2, room, 1), (4 - 4 + 1) + (3 - 2 + 1));
    EXPECT_EQ(rect_distance(6, 5, room, 1), 0);
}

TEST(Burlap2015Heuristic, BlockHeuristicAddsAgentToBlockMinusOne)
{
    const cleanup::CleanupWorld world(chair_map());
    const cleanup::Positions p = world.start();
    Subgoal g;
    g.kind = Subgoal::Kind::block_in_room;
    g.block = 0;
    g.region = 2; // the blue room (4..8, 3..6)
    // agent (4,2) to chair (4,1): 1 - 1 = 0; chair to the room: (0 + 1) + (2 + 1).
    EXPECT_EQ(heuristic(world, g, p), -4.0);
    g.kind = Subgoal::Kind::agent_in_room;
    EXPECT_EQ(heuristic(world, g, p), -3.0);
}

TEST(Burlap2015Regions, BfsTakesTheFirstDoorInObjectOrder)
{
    const cleanup::CleanupWorld world(two_door_map());
    const RegionGraph graph(world);
    EXPECT_TRUE(graph.connected(0, 0));
    EXPECT_TRUE(graph.connected(1, 1));
    const Region from = graph.region_of(6, 3);
    EXPECT_EQ(from, (Region{false, 0}));
    EXPECT_EQ(graph.region_of(6, 4), (Region{true, 1}));
    // Two routes of length 2; door0 comes first although door1 is nearer.
    EXPECT_EQ(graph.route(from, Region{false, 1}), (std::vector<Region>{{true, 0}, {false, 1}}));
    EXPECT_TRUE(graph.route(from, from).empty());
}

// From right under door1 the exact optimum is north (2 steps), but the 2015
// planner routes through door0: W, W, W, W to (2,3), N into the door, N into
// the room, the only shortest path to door0 (north anywhere else hits wall).
TEST(Burlap2015Planner, FollowsTheAbstractRouteNotTheShortestPath)
{
    const PlannerFixture f = make(two_door_map());
    const cleanup::GoalTask task = cleanup::GoalTask::parse(f.space->world().layout(), "agentInRoom(agent0, room1)");
    Burlap2015TaskPolicy pi(f.space, f.planner_world, task, f.space->start());
    EXPECT_EQ(exact_steps(*f.space, f.space->start(), task), 2);

    const std::vector<ActionId> expected{id(Action::west), id(Action::west), id(Action::west),
                                         id(Action::west), id(Action::north), id(Action::north)};
    StateId s = f.space->start();
    std::vector<ActionId> taken;
    while (taken.size() < 10 && pi.action(s) != id(Action::noop)) {
        const ActionId a = *pi.action(s);
        taken.push_back(a);
        s = f.space->next(s, a);
    }
    EXPECT_EQ(taken, expected);
    EXPECT_TRUE(task.satisfied(f.space->world(), f.space->positions(s)));
    EXPECT_EQ(pi.num_plans(), 1U); // the plan from the start covered every state on the way
    EXPECT_EQ(pi.cache_size(), 6U);
    EXPECT_EQ(pi.action(s), id(Action::noop)); // NoopOnTermPolicy
    EXPECT_FALSE(pi.is_right(f.space->start(), id(Action::north)));
    EXPECT_TRUE(pi.is_right(f.space->start(), id(Action::west)));
}

// Session 15549904ce1da6_1, episode 1, step 1: both west and pull are optimal
// for blockInRoom(block0, room2); the emulated A* picks west, so the agent
// counted the trainer's pull as wrong.
TEST(Burlap2015Planner, TieBetweenWestAndPullGoesToWest)
{
    const PlannerFixture f = make(chair_map());
    const cleanup::GoalTask task = cleanup::GoalTask::parse(f.space->world().layout(), "blockInRoom(block0, room2)");
    const StateId s0 = f.space->start();
    const StateId after_west = f.space->next(s0, id(Action::west));
    const StateId after_pull = f.space->next(s0, id(Action::pull));
    ASSERT_NE(after_pull, cleanup::StateSpace::none); // the chair has the wall behind it
    const auto here = exact_steps(*f.space, s0, task);
    ASSERT_TRUE(here);
    EXPECT_EQ(exact_steps(*f.space, after_west, task), *here - 1);
    EXPECT_EQ(exact_steps(*f.space, after_pull, task), *here - 1);

    Burlap2015TaskPolicy pi(f.space, f.planner_world, task, s0);
    EXPECT_EQ(pi.action(s0), id(Action::west));
    EXPECT_FALSE(pi.is_right(s0, id(Action::pull)));
    Eigen::VectorXd expected = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(cleanup::num_actions));
    expected[static_cast<Eigen::Index>(id(Action::west))] = 1.0;
    EXPECT_EQ(pi.distribution(s0), expected);
}

// A state off the cached plan triggers exactly one replan, whose entries then
// answer the states that follow; a cached state never replans.
TEST(Burlap2015Planner, ReplansOnlyOnACacheMiss)
{
    const PlannerFixture f = make(two_door_map());
    const cleanup::GoalTask task = cleanup::GoalTask::parse(f.space->world().layout(), "agentInRoom(agent0, room1)");
    Burlap2015TaskPolicy pi(f.space, f.planner_world, task, f.space->start());
    ASSERT_EQ(pi.num_plans(), 1U);
    (void)pi.action(f.space->start());
    EXPECT_EQ(pi.num_plans(), 1U);

    // (6,2) is not on the plan: replan from there; the route is again via door0.
    cleanup::Positions p = f.space->positions(f.space->start());
    p.agent_y = 2;
    const StateId off = *f.space->find(p);
    const ActionId first = *pi.action(off);
    EXPECT_EQ(pi.num_plans(), 2U);
    EXPECT_TRUE(first == id(Action::west) || first == id(Action::north));
    const StateId next = f.space->next(off, first);
    (void)pi.action(next);
    EXPECT_EQ(pi.num_plans(), 2U);
}

TEST(Burlap2015PlanCache, KeyIgnoresDirectionAndLaterWritesWin)
{
    PlanCache cache;
    cleanup::Positions p;
    p.agent_x = 3;
    p.agent_y = 2;
    p.block_x = {4};
    p.block_y = {1};
    p.direction = cleanup::Direction::north;
    cache.put(p, id(Action::east));
    p.direction = cleanup::Direction::west;
    EXPECT_EQ(cache.find(p), id(Action::east));
    cache.put(p, id(Action::pull));
    EXPECT_EQ(cache.find(p), id(Action::pull));
    EXPECT_EQ(cache.size(), 1U);
    p.block_x = {5};
    EXPECT_EQ(cache.find(p), std::nullopt);
}

TEST(Burlap2015AStar, SegmentEndsAtTheSubgoal)
{
    const cleanup::CleanupWorld world(two_door_map());
    const auto planner_world = planning_world(world);
    Subgoal door0;
    door0.kind = Subgoal::Kind::agent_in_door;
    door0.region = 0;
    const Segment seg = astar_segment(*planner_world, world.start(), door0);
    ASSERT_EQ(seg.actions.size(), 5U);
    EXPECT_EQ(seg.actions.back(), id(Action::north));
    EXPECT_EQ(seg.end.agent_x, 2);
    EXPECT_EQ(seg.end.agent_y, 4);
    EXPECT_EQ(seg.states.front(), world.start());
}

TEST(Burlap2015Planner, RejectsBadConfigurations)
{
    const cleanup::CleanupWorld world(two_door_map());
    Subgoal g;
    EXPECT_THROW(AmdpPlanner(std::make_shared<const cleanup::CleanupWorld>(world.layout()), g), std::invalid_argument);
    g.region = 7;
    EXPECT_THROW(AmdpPlanner(planning_world(world), g), std::invalid_argument);
    g.region = 0;
    g.kind = Subgoal::Kind::agent_in_door;
    EXPECT_THROW(AmdpPlanner(planning_world(world), g), std::invalid_argument);
}
