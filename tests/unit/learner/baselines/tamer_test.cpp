#include "learner/baselines/tamer.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

using namespace clicker::learner;
using namespace clicker::learner::baselines;

namespace {

Tamer make(std::uint64_t seed = 1)
{
    return Tamer(shaping::ActionTable(3, 2), TamerConfig{0.2, UniformDelay{0.2, 0.8}}, Rng(seed));
}

} // namespace

TEST(Tamer, TimedEventsGetDelayCredit)
{
    Tamer t = make();
    t.record_action(0, 0, 0.0, 1.0);
    t.record_action(1, 1, 1.0, 2.0);
    t.record_press(Feedback::reward, 1.5); // credit 0.5 to each event
    // Event 1 can still gain credit until 1.0 + 0.8.
    EXPECT_EQ(t.advance(1.7), 0u);
    EXPECT_EQ(t.h(0, 0), 0.0);
    EXPECT_EQ(t.advance(1.8), 1u);
    // H(0,0) = 0.2 (0.5 - 0) = 0.1
    EXPECT_DOUBLE_EQ(t.h(0, 0), 0.1);
    EXPECT_EQ(t.pending_events(), 1u);
    // A punish at 2.3: delays [0.3, 1.3] give event 2 credit 0.5/0.6.
    t.record_press(Feedback::punish, 2.3);
    EXPECT_EQ(t.advance(2.8), 1u);
    // h_e = 1 * 0.5 - 1 * (0.5 / 0.6) = -1/3; H(1,1) = 0.2 * (-1/3)
    EXPECT_NEAR(t.h(1, 1), 0.2 * (-1.0 / 3.0), 1e-12);
    EXPECT_EQ(t.pending_events(), 0u);
    // Both presses can no longer credit any event starting at or after 2.0.
    EXPECT_EQ(t.pending_presses(), 1u); // 2.3 > 2.0 + 0.2 still could
    t.record_action(2, 0, 2.0, 3.0);
    EXPECT_EQ(t.flush(), 1u);
    // Event [2,3] from the press at 2.3: delays [-0.7, 0.3] -> [0.2, 0.3]: 1/6.
    EXPECT_NEAR(t.h(2, 0), 0.2 * (-1.0 / 6.0), 1e-12);
}

TEST(Tamer, SilenceIsNotALabel)
{
    Tamer t = make();
    t.record_action(0, 1, 0.0, 1.0);
    t.record_press(1.0, 1.0); // full credit
    t.advance(2.0);
    EXPECT_DOUBLE_EQ(t.h(0, 1), 0.2);
    // The same state-action again, no press: H is not pulled toward 0.
    t.record_action(0, 1, 2.0, 3.0);
    EXPECT_EQ(t.advance(10.0), 1u);
    EXPECT_DOUBLE_EQ(t.h(0, 1), 0.2);
}

TEST(Tamer, UntimedObserveIsPerStep)
{
    Tamer t = make();
    t.observe(Transition{0, 1, 1, 0.0, false}, HumanInput{Feedback::reward, std::nullopt});
    EXPECT_DOUBLE_EQ(t.h(0, 1), 0.2);
    t.observe(Transition{0, 1, 1, 0.0, false}, HumanInput{Feedback::punish, std::nullopt});
    // 0.2 + 0.2 (-1 - 0.2) = -0.04
    EXPECT_NEAR(t.h(0, 1), -0.04, 1e-15);
    t.observe(Transition{0, 1, 1, 0.0, false}, HumanInput{Feedback::none, 1});
    EXPECT_NEAR(t.h(0, 1), -0.04, 1e-15);
}

TEST(Tamer, GreedyWithRandomTies)
{
    Tamer t = make();
    // All zero: a tie, both actions get chosen.
    int zeros = 0;
    for (int i = 0; i < 400; ++i)
        zeros += t.choose_action(0) == 0 ? 1 : 0;
    EXPECT_GT(zeros, 150);
    EXPECT_LT(zeros, 250);
    Eigen::VectorXd p = t.action_distribution(0);
    EXPECT_DOUBLE_EQ(p(0), 0.5);
    EXPECT_DOUBLE_EQ(p(1), 0.5);
    t.observe(Transition{0, 1, 1, 0.0, false}, HumanInput{Feedback::reward, std::nullopt});
    for (int i = 0; i < 50; ++i)
        EXPECT_EQ(t.choose_action(0), 1u);
    p = t.action_distribution(0);
    EXPECT_DOUBLE_EQ(p(0), 0.0);
    EXPECT_DOUBLE_EQ(p(1), 1.0);
}

TEST(Tamer, RejectsBadInput)
{
    EXPECT_THROW(Tamer(shaping::ActionTable(1, 2), TamerConfig{0.0, {}}, Rng(1)), std::invalid_argument);
    EXPECT_THROW(Tamer(shaping::ActionTable(1, 2), TamerConfig{0.2, UniformDelay{1.0, 0.5}}, Rng(1)),
                 std::invalid_argument);
    Tamer t = make();
    t.record_action(0, 0, 1.0, 2.0);
    EXPECT_THROW(t.record_action(0, 0, 1.5, 3.0), std::invalid_argument); // overlaps
    EXPECT_THROW(t.record_action(0, 0, 3.0, 2.5), std::invalid_argument); // ends first
    EXPECT_THROW(t.record_action(0, 2, 3.0, 4.0), std::invalid_argument); // no action 2
    EXPECT_THROW((void)t.h(3, 0), std::invalid_argument);
}
