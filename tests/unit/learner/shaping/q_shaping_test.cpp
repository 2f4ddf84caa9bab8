#include "learner/shaping/q_shaping.hpp"

#include <gtest/gtest.h>

#include <array>
#include <stdexcept>
#include <utility>
#include <vector>

using namespace clicker::learner;
using namespace clicker::learner::shaping;

namespace {

HumanInput press(Feedback f)
{
    return HumanInput{f, std::nullopt};
}

HumanInput suggest(ActionId a)
{
    return HumanInput{Feedback::none, a};
}

QShaping make(Mode mode, double epsilon = 0.5, std::uint64_t seed = 1)
{
    return QShaping(ActionTable(3, 2), QShapingConfig{mode, 0.1, 0.9, epsilon}, Rng(seed));
}

} // namespace

// alpha 0.1, gamma 0.9, worked by hand.
TEST(QShaping, RewardAssignmentUpdatesByHand)
{
    QShaping q = make(Mode::sfra);
    // Q(0,1) = 0.1 (0 + 1 + 0.9*0 - 0) = 0.1
    q.observe(Transition{0, 1, 1, 0.0, false}, press(Feedback::reward));
    EXPECT_DOUBLE_EQ(q.q(0, 1), 0.1);
    // Q(1,0) = 0.1 (0 - 1 + 0.9*0.1 - 0) = -0.091
    q.observe(Transition{1, 0, 0, 0.0, false}, press(Feedback::punish));
    EXPECT_DOUBLE_EQ(q.q(1, 0), -0.091);
    // Terminal step with environment reward 1, no press: no bootstrap.
    // Q(0,1) = 0.1 + 0.1 (1 + 0 + 0 - 0.1) = 0.19
    q.observe(Transition{0, 1, 2, 1.0, true}, press(Feedback::none));
    EXPECT_DOUBLE_EQ(q.q(0, 1), 0.19);
    // A suggestion means nothing in SfRA: Q(2,0) = 0.1 (0 + 0 + 0.9*max(0.19, 0)) = 0.0171
    q.observe(Transition{2, 0, 0, 0.0, false}, suggest(0));
    EXPECT_DOUBLE_EQ(q.q(2, 0), 0.1 * 0.9 * 0.19);
    EXPECT_DOUBLE_EQ(q.q(0, 0), 0.0);
}

TEST(QShaping, ActionAssignmentUpdatesByHand)
{
    QShaping q = make(Mode::sfaa);
    // Suggested 0, took 0: Omega = +1. Q(0,0) = 0.1
    q.observe(Transition{0, 0, 1, 0.0, false}, suggest(0));
    EXPECT_DOUBLE_EQ(q.q(0, 0), 0.1);
    // Suggested 0, took 1: Omega = -1. Q(1,1) = 0.1 (-1 + 0.9*0.1) = -0.091
    q.observe(Transition{1, 1, 0, 0.0, false}, suggest(0));
    EXPECT_DOUBLE_EQ(q.q(1, 1), -0.091);
    // No suggestion (a press means nothing in SfAA): Q(1,0) = 0.1 (0 + 0.9*0) = 0
    q.observe(Transition{1, 0, 2, 0.0, false}, press(Feedback::reward));
    EXPECT_DOUBLE_EQ(q.q(1, 0), 0.0);
    // Suggested 1, took 0: Q(0,0) = 0.1 + 0.1 (-1 + 0.9*max(0, -0.091) - 0.1) = -0.01
    q.observe(Transition{0, 0, 1, 0.0, false}, suggest(1));
    EXPECT_NEAR(q.q(0, 0), -0.01, 1e-15);
}

TEST(QShaping, ShapingRewardValues)
{
    const QShaping ra = make(Mode::sfra);
    const Transition t{0, 1, 1, 0.0, false};
    EXPECT_EQ(ra.shaping_reward(t, press(Feedback::reward)), 1.0);
    EXPECT_EQ(ra.shaping_reward(t, press(Feedback::punish)), -1.0);
    EXPECT_EQ(ra.shaping_reward(t, press(Feedback::none)), 0.0);
    const QShaping aa = make(Mode::sfaa);
    EXPECT_EQ(aa.shaping_reward(t, suggest(1)), 1.0);
    EXPECT_EQ(aa.shaping_reward(t, suggest(0)), -1.0);
    EXPECT_EQ(aa.shaping_reward(t, press(Feedback::punish)), 0.0);
}

TEST(QShaping, BootstrapsOverApplicableActionsOnly)
{
    // State 1 is terminal-like: only action 2 ("exit").
    QShaping q(ActionTable({{0, 1}, {2}}, 3), QShapingConfig{Mode::sfra, 0.1, 0.9, 0.5}, Rng(1));
    q.observe(Transition{1, 2, 1, -1.0, true}, press(Feedback::none));
    EXPECT_DOUBLE_EQ(q.q(1, 2), -0.1);
    // max over {2} is -0.1, not the 0 of the inapplicable actions.
    q.observe(Transition{0, 0, 1, 0.0, false}, press(Feedback::none));
    EXPECT_DOUBLE_EQ(q.q(0, 0), 0.1 * 0.9 * -0.1);
    EXPECT_THROW(q.observe(Transition{1, 0, 1, 0.0, false}, press(Feedback::none)), std::invalid_argument);
    const Eigen::VectorXd p = q.action_distribution(1);
    EXPECT_DOUBLE_EQ(p(0), 0.0);
    EXPECT_DOUBLE_EQ(p(2), 1.0);
    EXPECT_EQ(q.choose_action(1), 2u);
}

TEST(QShaping, NeverVisitedStateIsUniformlyRandom)
{
    // epsilon 0: a visited state is always greedy, an unvisited one random.
    QShaping q = make(Mode::sfra, 0.0);
    q.observe(Transition{0, 1, 1, 0.0, false}, press(Feedback::reward));
    ASSERT_TRUE(q.visited(0));
    ASSERT_FALSE(q.visited(1));
    int zeros = 0;
    for (int i = 0; i < 1000; ++i) {
        EXPECT_EQ(q.choose_action(0), 1u);
        zeros += q.choose_action(1) == 0 ? 1 : 0;
    }
    EXPECT_GT(zeros, 400);
    EXPECT_LT(zeros, 600);
    const Eigen::VectorXd unvisited = q.action_distribution(1);
    EXPECT_DOUBLE_EQ(unvisited(0), 0.5);
    EXPECT_DOUBLE_EQ(unvisited(1), 0.5);
    const Eigen::VectorXd greedy = q.action_distribution(0);
    EXPECT_DOUBLE_EQ(greedy(0), 0.0);
    EXPECT_DOUBLE_EQ(greedy(1), 1.0);
}

TEST(QShaping, EpsilonGreedyDistribution)
{
    QShaping q(ActionTable(2, 3), QShapingConfig{Mode::sfra, 0.1, 0.9, 0.5}, Rng(11));
    q.observe(Transition{0, 2, 1, 0.0, false}, press(Feedback::reward)); // Q(0,2) = 0.1
    Eigen::VectorXd p = q.action_distribution(0);
    EXPECT_DOUBLE_EQ(p(0), 0.5 / 3);
    EXPECT_DOUBLE_EQ(p(1), 0.5 / 3);
    EXPECT_DOUBLE_EQ(p(2), 0.5 / 3 + 0.5);
    EXPECT_DOUBLE_EQ(p.sum(), 1.0);
    // Two tied greedy actions share the greedy mass.
    q.observe(Transition{0, 1, 1, 0.0, false}, press(Feedback::reward)); // Q(0,1) = 0.1
    p = q.action_distribution(0);
    EXPECT_DOUBLE_EQ(p(0), 0.5 / 3);
    EXPECT_DOUBLE_EQ(p(1), 0.5 / 3 + 0.25);
    EXPECT_DOUBLE_EQ(p(2), 0.5 / 3 + 0.25);
    // choose_action follows it.
    std::array<int, 3> counts{};
    const int n = 30000;
    for (int i = 0; i < n; ++i)
        ++counts[q.choose_action(0)];
    for (Eigen::Index a = 0; a < 3; ++a)
        EXPECT_NEAR(counts[static_cast<std::size_t>(a)] / static_cast<double>(n), p(a), 0.015);
}

TEST(QShaping, DeterministicForASeed)
{
    const auto run = [](std::uint64_t seed) {
        QShaping q = make(Mode::sfaa, 0.5, seed);
        std::vector<ActionId> actions;
        StateId s = 0;
        for (int i = 0; i < 200; ++i) {
            const ActionId a = q.choose_action(s);
            actions.push_back(a);
            const StateId next = (s + a + 1) % 3;
            q.observe(Transition{s, a, next, 0.0, false}, suggest(s % 2));
            s = next;
        }
        return std::make_pair(actions, Eigen::MatrixXd(q.q_table()));
    };
    const auto a = run(42);
    const auto b = run(42);
    EXPECT_EQ(a.first, b.first);
    EXPECT_EQ(a.second, b.second);
    EXPECT_NE(a.first, run(43).first);
}

TEST(QShaping, RejectsBadParameters)
{
    EXPECT_THROW(QShaping(ActionTable(1, 2), QShapingConfig{Mode::sfra, 1.5, 0.9, 0.5}, Rng(1)),
                 std::invalid_argument);
    EXPECT_THROW(QShaping(ActionTable(1, 2), QShapingConfig{Mode::sfra, 0.1, -0.1, 0.5}, Rng(1)),
                 std::invalid_argument);
    EXPECT_THROW(QShaping(ActionTable(1, 2), QShapingConfig{Mode::sfra, 0.1, 0.9, 2.0}, Rng(1)),
                 std::invalid_argument);
    QShaping q = make(Mode::sfra);
    EXPECT_THROW((void)q.choose_action(3), std::invalid_argument);
    EXPECT_THROW((void)q.q(0, 2), std::invalid_argument);
}
