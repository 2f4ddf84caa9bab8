#include "learner/burlap2015/burlap2015_task_policy.hpp"
#include "learner/burlap2015/plan_memo.hpp"
#include "learner/cleanup/ascii_map.hpp"
#include "learner/cleanup/goal_task.hpp"
#include "learner/cleanup/state_space.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <optional>
#include <vector>

using namespace clicker::learner;
using namespace clicker::learner::burlap2015;

namespace {

// Two rooms, two doors and a chair: both task kinds plan through regions.
cleanup::Layout two_room_chair_map()
{
    return cleanup::layout_from_ascii({"#########",
                                       "#mmmmmmm#",
                                       "#mmmmmmm#",
                                       "##+###+##",
                                       "#rrrArrr#",
                                       "#rrr0rrr#",
                                       "#########"},
                                      "rm");
}

// Every state's action, asked in state order, from one policy.
std::vector<std::optional<ActionId>> actions_in_order(const std::shared_ptr<const cleanup::StateSpace>& space,
                                                      const cleanup::GoalTask& task, std::shared_ptr<PlanMemo> memo,
                                                      std::size_t* plans = nullptr)
{
    Burlap2015TaskPolicy pi(space, planning_world(space->world()), task, space->start(), std::move(memo));
    std::vector<std::optional<ActionId>> out;
    for (StateId s = 0; s < space->size(); ++s) {
        out.push_back(pi.action(s));
    }
    if (plans) {
        *plans = pi.num_plans();
    }
    return out;
}

} // namespace

// The memo must change nothing a session sees: the same actions for every
// state, asked in the same order, with the policy's own cache history.
TEST(Burlap2015PlanMemo, APolicyWithTheMemoActsExactlyAsOneWithout)
{
    const auto space = std::make_shared<const cleanup::StateSpace>(cleanup::CleanupWorld(two_room_chair_map()));
    for (const char* name : {"agentInRoom(agent0, room1)", "blockInRoom(block0, room1)"}) {
        const auto task = cleanup::GoalTask::parse(space->world().layout(), name);
        const auto alone = actions_in_order(space, task, nullptr);
        auto memo = std::make_shared<PlanMemo>();
        std::size_t first_plans = 0;
        EXPECT_EQ(actions_in_order(space, task, memo, &first_plans), alone) << name;
        ASSERT_GT(first_plans, 1U) << name; // the walk missed the cache, so it replanned
        EXPECT_EQ(memo->size(), first_plans) << name;
        // A second session answers from the memo: same actions, no new search.
        EXPECT_EQ(actions_in_order(space, task, memo), alone) << name;
        EXPECT_EQ(memo->size(), first_plans) << name;
    }
}

TEST(Burlap2015PlanMemo, KeepsTasksAndDirectionsApart)
{
    PlanMemo memo;
    cleanup::Positions p;
    p.agent_x = 3;
    p.agent_y = 2;
    p.block_x = {4};
    p.block_y = {1};
    Subgoal room1;
    room1.region = 1;
    Subgoal block_room1 = room1;
    block_room1.kind = Subgoal::Kind::block_in_room;
    (void)memo.insert(room1, p, {{plan_key(p), 1}});
    EXPECT_EQ(memo.find(block_room1, p), nullptr);
    p.direction = cleanup::Direction::north;
    EXPECT_EQ(memo.find(room1, p), nullptr);
    p.direction = cleanup::Direction::south;
    ASSERT_NE(memo.find(room1, p), nullptr);
    // The first entries stored for a key are kept.
    const auto kept = memo.insert(room1, p, {});
    EXPECT_EQ(kept->size(), 1U);
}
