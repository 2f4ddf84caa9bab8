#include "learner/cleanup/layout_json.hpp"
#include "learner/planning/environment_plans.hpp"

#include <gtest/gtest.h>

#include <filesystem>

namespace clicker::learner::planning {
namespace {

const cleanup::Environment& chair_environment()
{
    static const auto envs = cleanup::load_environments(std::filesystem::path(CLICKER_FIXTURES_DIR) /
                                                        "lambdas-2015" / "environments.json");
    return envs.at(3); // "Move the blue chair to the purple room"
}

TEST(EnvironmentPlans, BlueChairRoom)
{
    const auto& env = chair_environment();
    const EnvironmentPlans plans(env.layout, env.task_hypotheses);
    ASSERT_EQ(plans.num_tasks(), 6U);
    EXPECT_EQ(plans.space()->size(), 2550U);
    for (std::size_t t = 0; t < plans.num_tasks(); ++t) {
        EXPECT_EQ(plans.planner(t)->task().name(), env.task_hypotheses[t]);
        EXPECT_EQ(&plans.planner(t)->space(), plans.space().get()); // one shared space
    }
    const StateId start = plans.space()->start();
    // Agent (4,1) to the magenta room through door0 or door1: 4 steps to the
    // door of the red room, 4 more to (2,7) or (6,7).
    EXPECT_EQ(plans.planner(plans.task_index("agentInRoom(agent0, room3)"))->distance(start), 8U);
    // The chair (4,2) to the magenta room: step around it (2), push it two
    // cells sideways under a door (2), step below it (2), push it north
    // through both doors into the room (5).
    const std::size_t truth = plans.task_index(env.true_task);
    EXPECT_EQ(plans.planner(truth)->distance(start), 11U);

    const auto policies = plans.make_policies();
    ASSERT_EQ(policies.size(), 6U);
    for (const auto& policy : policies) {
        EXPECT_NEAR(policy->distribution(start).sum(), 1.0, 1e-12);
    }
    // The true task starts with east or west (either side of the chair).
    const std::vector<ActionId> first = plans.planner(truth)->optimal_actions(start);
    EXPECT_EQ(first, (std::vector<ActionId>{cleanup::id(cleanup::Action::east), cleanup::id(cleanup::Action::west)}));
    EXPECT_GT(plans.memory_bytes(), plans.space()->memory_bytes());
    EXPECT_THROW((void)plans.task_index("agentInRoom(agent0, room0)"), std::invalid_argument); // true at the start
    EXPECT_THROW((void)plans.planner(6), std::invalid_argument);
}

// The tie the fixture README describes (session 15549904ce1da6_1, step 1):
// agent (4,2) above the chair (4,1), task "chair in the blue room". Pull
// (chair to (4,2)), round to (3,2), push it east twice, step below it, push
// north twice: 9. West, down, push east twice, up and east to (6,2), pull
// (chair to (6,2)), push north twice: also 9. North and south bump walls
// and east leads away: the optimal set is {west, pull}.
TEST(EnvironmentPlans, WestAndPullTieForTheChairInTheBlueRoom)
{
    const auto& env = chair_environment();
    const EnvironmentPlans plans(env.layout, env.task_hypotheses);
    cleanup::Positions p = plans.space()->positions(0);
    p.agent_x = 4;
    p.agent_y = 2;
    p.block_x[0] = 4;
    p.block_y[0] = 1;
    const StateId s = plans.space()->find(p).value();
    const auto& planner = plans.planner(plans.task_index("blockInRoom(block0, room2)"));
    EXPECT_EQ(planner->distance(s), 9U);
    EXPECT_EQ(planner->optimal_actions(s),
              (std::vector<ActionId>{cleanup::id(cleanup::Action::west), cleanup::id(cleanup::Action::pull)}));
}

TEST(EnvironmentPlans, RejectsBadTaskLists)
{
    const auto& env = chair_environment();
    EXPECT_THROW(EnvironmentPlans(env.layout, {}), std::invalid_argument);
    EXPECT_THROW(EnvironmentPlans(env.layout, {"blockInRoom(block3, room0)"}), std::invalid_argument);
}

} // namespace
} // namespace clicker::learner::planning
