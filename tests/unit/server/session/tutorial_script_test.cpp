// The tutorial's prompt rules on their own: which prompt starts with which
// step, what ends it, and that a replay from credited values ends the same.
#include "server/session/tutorial_script.hpp"

#include <gtest/gtest.h>

namespace {

using namespace clicker;
using session::PromptOutcome;
using session::StepFacts;
using session::TutorialScript;
using training::PromptAsk;
using training::PromptWhen;
using training::TutorialPrompt;

TutorialPrompt prompt(std::string id, PromptWhen when, PromptAsk ask, std::vector<std::string> after = {}, int steps = 3)
{
    TutorialPrompt p;
    p.id = std::move(id);
    p.when = when;
    p.ask = ask;
    p.after = std::move(after);
    p.steps = steps;
    p.text = "text";
    return p;
}

StepFacts moved(std::int64_t i, bool optimal) { return {i, true, optimal, false}; }
StepFacts still(std::int64_t i, bool goal = false) { return {i, false, std::nullopt, goal}; }

const std::vector<TutorialPrompt>& prompts()
{
    static const std::vector<TutorialPrompt> p{
        prompt("start", PromptWhen::start, PromptAsk::none, {}, 1),
        prompt("reward", PromptWhen::right_move, PromptAsk::reward),
        prompt("punish", PromptWhen::wrong_move, PromptAsk::punish),
        prompt("quiet", PromptWhen::any, PromptAsk::nothing, {"reward"}, 2),
        prompt("stuck", PromptWhen::still, PromptAsk::punish, {"punish"}),
        prompt("finish", PromptWhen::goal, PromptAsk::finish, {"reward"}),
    };
    return p;
}

TEST(TutorialScript, PromptsFollowTheStepsNotTheirNumbers)
{
    TutorialScript t(prompts());
    ASSERT_NE(t.step_taken(moved(0, true)), nullptr);
    EXPECT_EQ(t.open()->id, "start");
    EXPECT_FALSE(t.holds(0));
    EXPECT_EQ(t.window_closed(0, 0)->outcome, PromptOutcome::shown);
    // A wrong move first: the punish prompt, although reward is listed before it.
    EXPECT_EQ(t.step_taken(moved(1, false))->id, "punish");
    EXPECT_TRUE(t.holds(1));
    EXPECT_FALSE(t.press(1, 1)); // the wrong button: still waiting
    const auto done = t.press(1, -1);
    ASSERT_TRUE(done);
    EXPECT_EQ(done->outcome, PromptOutcome::done);
    EXPECT_EQ(done->prompt->id, "punish");
    EXPECT_FALSE(t.window_closed(1, -1)); // ended already
    // Standing still at the goal is not "still"; the finish prompt waits for the reward one.
    EXPECT_EQ(t.step_taken(still(2, true)), nullptr);
    t.window_closed(2, 0);
    EXPECT_EQ(t.step_taken(moved(3, true))->id, "reward");
    EXPECT_EQ(t.window_closed(3, 0)->outcome, PromptOutcome::missed); // its time ran out
    // "quiet": two steps without a press.
    EXPECT_EQ(t.step_taken(moved(4, true))->id, "quiet");
    EXPECT_FALSE(t.window_closed(4, 0));
    EXPECT_EQ(t.window_closed(5, 0)->outcome, PromptOutcome::done);
    EXPECT_EQ(t.step_taken(still(6))->id, "stuck");
    t.window_closed(6, 0);
    EXPECT_EQ(t.step_taken(still(7, true))->id, "finish");
    EXPECT_FALSE(t.window_closed(7, 0));
    EXPECT_EQ(t.finished(8)->outcome, PromptOutcome::done);
    EXPECT_EQ(t.step_taken(moved(9, true)), nullptr); // each prompt is shown once
}

TEST(TutorialScript, APressDuringASilenceMissesIt)
{
    TutorialScript t(prompts());
    t.step_taken(moved(0, true));
    t.window_closed(0, 0);
    t.step_taken(moved(1, true)); // reward
    t.press(1, 1);
    EXPECT_EQ(t.step_taken(moved(2, true))->id, "quiet");
    t.window_closed(2, 1);
    EXPECT_EQ(t.window_closed(3, 0)->outcome, PromptOutcome::missed);
}

TEST(TutorialScript, AReplayFromCreditedValuesEndsTheSame)
{
    // Live: the asked press ends the prompt; a replay sees the step's credited value.
    TutorialScript live(prompts());
    TutorialScript replay(prompts());
    live.step_taken(moved(0, false));
    replay.step_taken(moved(0, false));
    live.window_closed(0, 0);
    replay.window_closed(0, 0);
    live.step_taken(moved(1, false));
    replay.step_taken(moved(1, false));
    const auto a = live.press(1, -1);
    const auto b = replay.window_closed(1, -1);
    ASSERT_TRUE(a && b);
    EXPECT_EQ(a->outcome, b->outcome);
    EXPECT_EQ(a->prompt->id, b->prompt->id);
}

} // namespace
