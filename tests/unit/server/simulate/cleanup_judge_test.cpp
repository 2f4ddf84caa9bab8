// The simulated human's judgement in the tutorial house ("Move to the blue
// room"): the dog starts at (4, 2) in the red room; the blue room's door is
// at (6, 4), so the shortest way in takes 5 moves (2 east, 3 north, in any
// order that stays off the walls): north and east are right at the start,
// south, west, pull and staying are wrong.
#include "learner/cleanup/cleanup_world.hpp"
#include "learner/cleanup/layout_json.hpp"
#include "server/simulate/cleanup_judge.hpp"

#include <gtest/gtest.h>

using namespace clicker;
using learner::cleanup::Action;
using nlohmann::json;

namespace {

std::shared_ptr<const learner::planning::EnvironmentPlans> tutorial_plans()
{
    const auto envs = learner::cleanup::load_environments(std::filesystem::path(CLICKER_SOURCE_DIR) /
                                                          "studies/need-for-speed/environments.json");
    const auto& e = envs.at(0);
    EXPECT_EQ(e.command, "Move to the blue room");
    return std::make_shared<const learner::planning::EnvironmentPlans>(e.layout, e.task_hypotheses);
}

learner::ActionId action_id(Action a) { return static_cast<learner::ActionId>(a); }

} // namespace

TEST(CleanupJudge, RightActionsAreTheShortestWaysToTheTargetRoom)
{
    const simulate::CleanupJudge judge(tutorial_plans(), "agentInRoom(agent0, room1)");
    const auto start = simulate::parse_positions(json::parse(R"({"agent":{"x":4,"y":2,"direction":"south"},"blocks":[]})"));
    ASSERT_TRUE(start);
    const auto s = judge.state_of(*start);
    ASSERT_TRUE(s);
    EXPECT_TRUE(judge.is_right(*s, action_id(Action::north)));
    EXPECT_TRUE(judge.is_right(*s, action_id(Action::east)));
    EXPECT_FALSE(judge.is_right(*s, action_id(Action::south)));
    EXPECT_FALSE(judge.is_right(*s, action_id(Action::west)));
    EXPECT_FALSE(judge.is_right(*s, action_id(Action::pull)));
    EXPECT_FALSE(judge.is_right(*s, action_id(Action::noop)));
    EXPECT_FALSE(judge.at_goal(*s));

    // Inside the blue room the task is done: only staying is right.
    const auto inside = judge.state_of(*simulate::parse_positions(
        json::parse(R"({"agent":{"x":6,"y":5,"direction":"north"},"blocks":[]})")));
    ASSERT_TRUE(inside);
    EXPECT_TRUE(judge.at_goal(*inside));
    EXPECT_TRUE(judge.is_right(*inside, action_id(Action::noop)));
    EXPECT_FALSE(judge.is_right(*inside, action_id(Action::south)));
}

TEST(CleanupJudge, TheOtherHypothesisJudgesTheOtherWay)
{
    // The green room (room0) is through the door at (2, 4): west and north are right.
    const simulate::CleanupJudge judge(tutorial_plans(), "agentInRoom(agent0, room0)");
    const auto s = judge.state_of(*simulate::parse_positions(
        json::parse(R"({"agent":{"x":4,"y":2,"direction":"south"},"blocks":[]})")));
    ASSERT_TRUE(s);
    EXPECT_TRUE(judge.is_right(*s, action_id(Action::west)));
    EXPECT_TRUE(judge.is_right(*s, action_id(Action::north)));
    EXPECT_FALSE(judge.is_right(*s, action_id(Action::east)));
}

TEST(CleanupJudge, MalformedPositionsAreRefused)
{
    EXPECT_FALSE(simulate::parse_positions(json::parse(R"({"agent":{"x":"4","y":2},"blocks":[]})")));
    EXPECT_FALSE(simulate::parse_positions(json::parse(R"({"agent":{"x":4,"y":2}})")));
    EXPECT_FALSE(simulate::parse_positions(json::parse(R"([1,2])")));
    EXPECT_THROW(simulate::CleanupJudge(tutorial_plans(), "agentInRoom(agent0, room7)"), std::invalid_argument);
}
