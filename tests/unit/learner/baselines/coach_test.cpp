#include "learner/baselines/coach.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

using namespace clicker::learner;
using namespace clicker::learner::baselines;

namespace {

HumanInput feedback_press(Feedback f)
{
    return HumanInput{f, std::nullopt};
}

} // namespace

// alpha 0.5, lambda 0.5, d 0; two states, two actions, theta = 0 at first.
TEST(Coach, TraceAndThetaByHand)
{
    Coach c(shaping::ActionTable(2, 2), CoachConfig{0.5, 0.5, 0}, Rng(1));
    // Step 1: s0, a0, +1. grad row 0 = [1 - 0.5, -0.5]; e = that; theta = 0.5 e.
    c.observe(Transition{0, 0, 1, 0.0, false}, feedback_press(Feedback::reward));
    EXPECT_DOUBLE_EQ(c.trace()(0, 0), 0.5);
    EXPECT_DOUBLE_EQ(c.trace()(0, 1), -0.5);
    EXPECT_DOUBLE_EQ(c.theta()(0, 0), 0.25);
    EXPECT_DOUBLE_EQ(c.theta()(0, 1), -0.25);
    // Step 2: s1, a1, no feedback. e decays to [0.25, -0.25] (written back),
    // row 1 gains [-0.5, 0.5]; theta unchanged.
    c.observe(Transition{1, 1, 0, 0.0, false}, feedback_press(Feedback::none));
    EXPECT_DOUBLE_EQ(c.trace()(0, 0), 0.25);
    EXPECT_DOUBLE_EQ(c.trace()(0, 1), -0.25);
    EXPECT_DOUBLE_EQ(c.trace()(1, 0), -0.5);
    EXPECT_DOUBLE_EQ(c.trace()(1, 1), 0.5);
    EXPECT_DOUBLE_EQ(c.theta()(1, 0), 0.0);
    // Step 3: s0, a1, -1. pi(.|s0) = softmax(0.25, -0.25): p0 = 1 / (1 + e^-0.5).
    const double p0 = 1.0 / (1.0 + std::exp(-0.5));
    c.observe(Transition{0, 1, 1, 0.0, false}, feedback_press(Feedback::punish));
    const double e00 = 0.125 - p0;
    const double e01 = -0.125 + p0; // 1 - p1 = p0
    EXPECT_NEAR(c.trace()(0, 0), e00, 1e-12);
    EXPECT_NEAR(c.trace()(0, 1), e01, 1e-12);
    EXPECT_NEAR(c.trace()(1, 0), -0.25, 1e-12);
    EXPECT_NEAR(c.trace()(1, 1), 0.25, 1e-12);
    EXPECT_NEAR(c.theta()(0, 0), 0.25 - 0.5 * e00, 1e-12);
    EXPECT_NEAR(c.theta()(0, 1), -0.25 - 0.5 * e01, 1e-12);
    EXPECT_NEAR(c.theta()(1, 0), 0.125, 1e-12);
    EXPECT_NEAR(c.theta()(1, 1), -0.125, 1e-12);
    // The policy is the softmax of theta.
    const Eigen::VectorXd pi = c.action_distribution(1);
    EXPECT_NEAR(pi(0), 1.0 / (1.0 + std::exp(-0.25)), 1e-12);
    EXPECT_NEAR(pi.sum(), 1.0, 1e-12);
}

TEST(Coach, DelayPairsFeedbackWithAnEarlierAction)
{
    Coach c(shaping::ActionTable(2, 2), CoachConfig{1.0, 0.0, 1}, Rng(1));
    // Step 1's feedback has no step 1 earlier: nothing happens.
    c.observe(Transition{0, 0, 1, 0.0, false}, feedback_press(Feedback::reward));
    EXPECT_DOUBLE_EQ(c.theta().cwiseAbs().sum(), 0.0);
    EXPECT_DOUBLE_EQ(c.trace().cwiseAbs().sum(), 0.0);
    // Step 2's feedback is about step 1's (s0, a0).
    c.observe(Transition{1, 1, 0, 0.0, false}, feedback_press(Feedback::reward));
    EXPECT_DOUBLE_EQ(c.theta()(0, 0), 0.5);
    EXPECT_DOUBLE_EQ(c.theta()(0, 1), -0.5);
    EXPECT_DOUBLE_EQ(c.theta()(1, 0), 0.0);
    EXPECT_DOUBLE_EQ(c.theta()(1, 1), 0.0);
}

TEST(Coach, TerminalStepClearsTraceAndQueue)
{
    Coach c(shaping::ActionTable(2, 2), CoachConfig{1.0, 0.9, 1}, Rng(1));
    c.observe(Transition{0, 0, 1, 0.0, false}, feedback_press(Feedback::none));
    c.observe(Transition{1, 1, 0, 1.0, true}, feedback_press(Feedback::none));
    EXPECT_DOUBLE_EQ(c.trace().cwiseAbs().sum(), 0.0);
    // The next episode starts afresh: its first step again updates nothing.
    c.observe(Transition{0, 1, 1, 0.0, false}, feedback_press(Feedback::reward));
    EXPECT_DOUBLE_EQ(c.theta().cwiseAbs().sum(), 0.0);
}

TEST(Coach, SoftmaxOverApplicableActions)
{
    Coach c(shaping::ActionTable({{0, 1}, {2}}, 3), CoachConfig{}, Rng(5));
    const Eigen::VectorXd p = c.action_distribution(0);
    EXPECT_DOUBLE_EQ(p(0), 0.5);
    EXPECT_DOUBLE_EQ(p(1), 0.5);
    EXPECT_DOUBLE_EQ(p(2), 0.0);
    EXPECT_EQ(c.choose_action(1), 2u);
    // The gradient never touches inapplicable actions.
    c.observe(Transition{0, 0, 1, 0.0, false}, feedback_press(Feedback::reward));
    EXPECT_DOUBLE_EQ(c.theta()(0, 2), 0.0);
    EXPECT_THROW(c.observe(Transition{1, 0, 1, 0.0, false}, feedback_press(Feedback::none)), std::invalid_argument);
}

TEST(Coach, SamplesFromItsPolicyDeterministically)
{
    Coach c(shaping::ActionTable(1, 2), CoachConfig{1.0, 0.0, 0}, Rng(9));
    // Two rewards for action 1 make it the likelier one; the draws follow pi.
    c.observe(Transition{0, 1, 0, 0.0, false}, feedback_press(Feedback::reward));
    c.observe(Transition{0, 1, 0, 0.0, false}, feedback_press(Feedback::reward));
    const Eigen::VectorXd p = c.action_distribution(0);
    int ones = 0;
    const int n = 20000;
    for (int i = 0; i < n; ++i)
        ones += c.choose_action(0) == 1 ? 1 : 0;
    EXPECT_NEAR(ones / static_cast<double>(n), p(1), 0.015);
    Coach a(shaping::ActionTable(1, 2), CoachConfig{}, Rng(3));
    Coach b(shaping::ActionTable(1, 2), CoachConfig{}, Rng(3));
    for (int i = 0; i < 100; ++i)
        EXPECT_EQ(a.choose_action(0), b.choose_action(0));
}

TEST(Coach, RejectsBadParameters)
{
    EXPECT_THROW(Coach(shaping::ActionTable(1, 2), CoachConfig{0.0, 0.0, 0}, Rng(1)), std::invalid_argument);
    EXPECT_THROW(Coach(shaping::ActionTable(1, 2), CoachConfig{0.1, 1.5, 0}, Rng(1)), std::invalid_argument);
}
