// The simulated human's judgement in the chase task: a rat arriving at the
// middle of the north edge is chased away by running north (right); running
// east lets it in (wrong). The judged arrival is the one the step names as
// `observed`, not the next one the page now shows.
#include "learner/chase/chase_task.hpp"
#include "server/simulate/chase_judge.hpp"

#include <gtest/gtest.h>

using namespace clicker;
using nlohmann::json;
namespace lch = learner::chase;

TEST(ChaseJudge, RunningTowardTheArrivalsEdgeIsRightAnyOtherEdgeWrong)
{
    const simulate::ChaseJudge judge;
    const json step = json::parse(R"({"type":"step","index":4,"action":"north","observed":{"edge":"north","point":1},
                                      "outcome":"chased_away","state":{"arrival":{"edge":"west","point":0}}})");
    // The state shown before the step is ignored: the step says what it answered.
    const auto s = judge.acted_in(step, lch::observation(lch::Edge::south, 2));
    ASSERT_TRUE(s);
    EXPECT_EQ(*s, lch::observation(lch::Edge::north, 1));
    const auto north = judge.action_of("north");
    const auto east = judge.action_of("east");
    ASSERT_TRUE(north && east);
    EXPECT_EQ(judge.judge(*s, *north), std::optional<bool>(true));
    EXPECT_EQ(judge.judge(*s, *east), std::optional<bool>(false));
    EXPECT_EQ(judge.action_name(*east), "east");

    const auto next = judge.shown_state(step["state"]);
    ASSERT_TRUE(next);
    EXPECT_EQ(*next, lch::observation(lch::Edge::west, 0));
    EXPECT_EQ(judge.judge(*next, *judge.action_of("west")), std::optional<bool>(true));
    EXPECT_EQ(judge.suggestible_actions(), 0u); // chase blocks take feedback only
}

TEST(ChaseJudge, TheFinishRuleCountsARunOfActionsSeenRight)
{
    const simulate::ChaseJudge judge;
    simulate::JudgedStep right;
    right.seen_right = true;
    const simulate::JudgedStep wrong;
    EXPECT_EQ(judge.progress(0, right), 1);
    EXPECT_EQ(judge.progress(4, right), 5);
    EXPECT_EQ(judge.progress(4, wrong), 0);
}

TEST(ChaseJudge, MalformedArrivalsAreRefused)
{
    const simulate::ChaseJudge judge;
    EXPECT_FALSE(simulate::parse_arrival(json::parse(R"({"edge":"up","point":1})")));
    EXPECT_FALSE(simulate::parse_arrival(json::parse(R"({"edge":"north","point":3})")));
    EXPECT_FALSE(simulate::parse_arrival(json::parse(R"({"edge":"north","point":-1})")));
    EXPECT_FALSE(simulate::parse_arrival(json::parse(R"({"edge":"north"})")));
    EXPECT_FALSE(judge.shown_state(json::parse(R"({"agent":{"x":1,"y":1}})")));
    EXPECT_FALSE(judge.acted_in(json::parse(R"({"action":"north"})"), std::nullopt));
    EXPECT_FALSE(judge.action_of("exit"));
}
