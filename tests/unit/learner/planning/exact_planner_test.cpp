#include "learner/cleanup/ascii_map.hpp"
#include "learner/cleanup/goal_task.hpp"
#include "learner/cleanup/state_space.hpp"
#include "learner/planning/exact_planner.hpp"
#include "learner/planning/exact_task_policy.hpp"

#include "tests/unit/learner/support/cleanup_maps.hpp"

#include <gtest/gtest.h>

#include <map>
#include <memory>

namespace clicker::learner::planning {
namespace {

using namespace clicker::learner::testing;


// Hand-computed steps to the blue room (room1) from every cell, base 36:
// the red room's cells need |x - 6| + |y - 3| to (6,3) plus 2 through
// door1; the green room's first leave by door0 (2,4): |x-2| + |y-5| + 8.
const std::vector<std::string> blue_room_distances{
    "#########", //
    "#bab#000#", //
    "#a9a#000#", //
    "#989#000#", //
    "##7###1##", //
    "#7654323#", //
    "#8765434#", //
    "#9876545#", //
    "#########", //
};

struct ExactPlannerFixture {
    std::shared_ptr<const cleanup::StateSpace> space;
    std::shared_ptr<const ExactPlanner> planner;
};

ExactPlannerFixture plan(const std::vector<std::string>& map, std::string_view rooms, std::string_view task)
{
    const cleanup::Layout layout = cleanup::layout_from_ascii(map, rooms);
    auto space = std::make_shared<const cleanup::StateSpace>(cleanup::CleanupWorld(layout));
    auto planner = std::make_shared<const ExactPlanner>(space, cleanup::GoalTask::parse(layout, task));
    return {space, planner};
}

StateId agent_at(const cleanup::StateSpace& space, int x, int y)
{
    cleanup::Positions p = space.positions(0);
    p.agent_x = x;
    p.agent_y = y;
    return space.find(p).value();
}

TEST(ExactPlanner, AgentDistancesInTheBlueRoomMap)
{
    const auto [space, planner] = plan(blue_room_map, "gbr", "agentInRoom(agent0, room1)");
    EXPECT_EQ(planner->num_goal_states(), 9U);
    for (int y = 0; y < 9; ++y) {
        for (int x = 0; x < 9; ++x) {
            const char c = blue_room_distances[static_cast<std::size_t>(8 - y)][static_cast<std::size_t>(x)];
            if (c == '#') {
                continue;
            }
            const std::uint32_t expected = c <= '9' ? static_cast<std::uint32_t>(c - '0')
                                                    : static_cast<std::uint32_t>(c - 'a' + 10);
            EXPECT_EQ(planner->distance(agent_at(*space, x, y)), expected) << x << "," << y;
        }
    }
    // Start (4,2): north and east both bring it to distance 4.
    EXPECT_EQ(planner->optimal_actions(space->start()), (std::vector<ActionId>{N, E}));
    EXPECT_EQ(planner->optimal_actions(agent_at(*space, 6, 3)), (std::vector<ActionId>{N}));
    EXPECT_EQ(planner->optimal_actions(agent_at(*space, 6, 6)), (std::vector<ActionId>{X}));
    EXPECT_TRUE(planner->is_goal(agent_at(*space, 6, 6)));
    // Green room task: north and west.
    const auto green = plan(blue_room_map, "gbr", "agentInRoom(agent0, room0)");
    EXPECT_EQ(green.planner->distance(0), 5U);
    EXPECT_EQ(green.planner->optimal_actions(0), (std::vector<ActionId>{N, W}));
}

// A corridor: red room x 1..3, door at x 4, blue room x 5..6, one block.
const std::vector<std::string> corridor{
    "########", //
    "#A0r+bb#", //
    "########", //
};

TEST(ExactPlanner, BlockDistancesWithPushAndPull)
{
    const auto [space, planner] = plan(corridor, "rb", "blockInRoom(block0, room1)");
    // Hand-computed steps (rows agent x 1..6, columns block x 1..6; '-' is
    // impossible). West of the block: walk to it and push to x 5 (4 - a).
    // East of it: push it west to the wall, pull past it, then push east.
    const std::vector<std::string> expected{
        "-33300", // agent 1
        "4-2200", // agent 2
        "55-100", // agent 3
        "666-00", // agent 4 (door)
        "7777-0", // agent 5
        "88880-", // agent 6
    };
    EXPECT_EQ(space->size(), 30U);
    for (int a = 1; a <= 6; ++a) {
        for (int b = 1; b <= 6; ++b) {
            cleanup::Positions p = space->positions(0);
            p.agent_x = a;
            p.block_x[0] = b;
            const auto s = space->find(p);
            const char c = expected[static_cast<std::size_t>(a - 1)][static_cast<std::size_t>(b - 1)];
            ASSERT_EQ(s.has_value(), c != '-') << a << "," << b;
            if (s) {
                EXPECT_EQ(planner->distance(*s), static_cast<std::uint32_t>(c - '0')) << a << "," << b;
            }
        }
    }
    const auto state = [&](int a, int b) {
        cleanup::Positions p = space->positions(0);
        p.agent_x = a;
        p.block_x[0] = b;
        return space->find(p).value();
    };
    EXPECT_EQ(planner->optimal_actions(state(1, 2)), (std::vector<ActionId>{E}));
    EXPECT_EQ(planner->optimal_actions(state(2, 1)), (std::vector<ActionId>{P}));
    EXPECT_EQ(planner->optimal_actions(state(6, 3)), (std::vector<ActionId>{W}));
    EXPECT_EQ(planner->optimal_actions(state(1, 5)), (std::vector<ActionId>{X}));
    EXPECT_EQ(planner->optimal_mask(state(3, 4)), 1U << E);
}

TEST(ExactPlanner, UnreachableGoalKeepsEveryApplicableAction)
{
    // Without pull the agent cannot get back west of the block.
    const cleanup::Layout layout = cleanup::layout_from_ascii(corridor, "rb");
    auto space = std::make_shared<const cleanup::StateSpace>(
        cleanup::CleanupWorld(layout, cleanup::WorldOptions{false, true}));
    const ExactPlanner planner(space, cleanup::GoalTask::parse(layout, "blockInRoom(block0, room1)"));
    EXPECT_EQ(space->size(), 15U); // agent west of the block: 6 * 5 / 2 pairs
    EXPECT_EQ(planner.distance(0), 3U);
    cleanup::Positions p = space->positions(0);
    p.agent_x = 4;
    p.block_x[0] = 5;
    const StateId pushed = space->find(p).value();
    EXPECT_EQ(planner.distance(pushed), 0U);
    // Back to the red room: pushes only go east, so it cannot be done.
    const ExactPlanner back(space, cleanup::GoalTask::parse(layout, "blockInRoom(block0, room0)"));
    EXPECT_EQ(back.distance(0), 0U);
    const StateId stuck = pushed;
    EXPECT_EQ(back.distance(stuck), ExactPlanner::unreachable);
    EXPECT_EQ(back.optimal_actions(stuck), (std::vector<ActionId>{N, S, E, W}));
    EXPECT_THROW((void)back.distance(space->size()), std::invalid_argument);
}

TEST(ExactTaskPolicy, UniformOverTheOptimalSet)
{
    const auto [space, planner] = plan(blue_room_map, "gbr", "agentInRoom(agent0, room1)");
    ExactTaskPolicy policy(planner);
    const Eigen::VectorXd d = policy.distribution(space->start());
    ASSERT_EQ(d.size(), 6);
    EXPECT_DOUBLE_EQ(d(0), 0.5);
    EXPECT_DOUBLE_EQ(d(2), 0.5);
    EXPECT_DOUBLE_EQ(d(1) + d(3) + d(4) + d(5), 0.0);
    EXPECT_TRUE(policy.is_right(space->start(), N));
    EXPECT_TRUE(policy.is_right(space->start(), E));
    EXPECT_FALSE(policy.is_right(space->start(), S));
    EXPECT_FALSE(policy.is_right(space->start(), X));
    EXPECT_THROW((void)policy.is_right(space->start(), 6), std::invalid_argument);

    const StateId goal = agent_at(*space, 6, 6);
    EXPECT_DOUBLE_EQ(policy.distribution(goal)(5), 1.0);
    EXPECT_TRUE(policy.is_right(goal, X));
    EXPECT_FALSE(policy.is_right(goal, N));

    Rng rng(7);
    std::map<ActionId, int> counts;
    for (int i = 0; i < 2000; ++i) {
        ++counts[policy.act(space->start(), rng)];
    }
    EXPECT_EQ(counts.size(), 2U);
    EXPECT_GT(counts[N], 850);
    EXPECT_GT(counts[E], 850);
    EXPECT_EQ(policy.act(goal, rng), X);

    // Same seed, same choices.
    Rng a(42);
    Rng b(42);
    for (int i = 0; i < 50; ++i) {
        EXPECT_EQ(policy.act(space->start(), a), policy.act(space->start(), b));
    }
    EXPECT_THROW(ExactTaskPolicy(nullptr), std::invalid_argument);
}

TEST(ExactPlanner, SharedReverseGraphGivesTheSameDistances)
{
    const cleanup::Layout layout = cleanup::layout_from_ascii(corridor, "rb");
    auto space = std::make_shared<const cleanup::StateSpace>(cleanup::CleanupWorld(layout));
    const ReverseGraph reverse(*space);
    EXPECT_EQ(reverse.num_states(), space->size());
    const ExactPlanner a(space, reverse, cleanup::GoalTask::parse(layout, "blockInRoom(block0, room1)"));
    const ExactPlanner b(space, cleanup::GoalTask::parse(layout, "blockInRoom(block0, room1)"));
    for (StateId s = 0; s < space->size(); ++s) {
        EXPECT_EQ(a.distance(s), b.distance(s));
    }
    // Every predecessor edge is a real successor edge.
    for (StateId t = 0; t < space->size(); ++t) {
        for (const std::uint32_t s : reverse.predecessors(t)) {
            bool found = false;
            for (ActionId act = 0; act < X; ++act) {
                found = found || space->next(s, act) == t;
            }
            EXPECT_TRUE(found);
        }
    }
    const auto other = std::make_shared<const cleanup::StateSpace>(
        cleanup::CleanupWorld(cleanup::layout_from_ascii(blue_room_map, "gbr")));
    EXPECT_THROW(ExactPlanner(other, reverse, cleanup::GoalTask::parse(other->world().layout(),
                                                                       "agentInRoom(agent0, room1)")),
                 std::invalid_argument);
}

} // namespace
} // namespace clicker::learner::planning
