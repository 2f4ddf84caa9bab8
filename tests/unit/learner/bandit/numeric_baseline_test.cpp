#include "learner/bandit/numeric_baseline.hpp"

#include <gtest/gtest.h>

#include <set>
#include <stdexcept>

namespace clicker::learner::bandit {
namespace {

TEST(NumericBaseline, MMinus0ByHand)
{
    NumericBaseline m(2, 3, NumericVariant::m_minus_0, Rng(1), 0.2, 0.0);
    m.update(0, 1, Feedback::reward); // 0 + 0.2 (1 - 0) = 0.2
    EXPECT_DOUBLE_EQ(m.values()(0, 1), 0.2);
    m.update(0, 1, Feedback::reward); // 0.2 + 0.2 (0.8) = 0.36
    EXPECT_DOUBLE_EQ(m.values()(0, 1), 0.36);
    m.update(0, 1, Feedback::punish); // 0.36 + 0.2 (-1.36) = 0.088
    EXPECT_NEAR(m.values()(0, 1), 0.088, 1e-15);
    m.update(0, 1, Feedback::none); // ignored
    EXPECT_NEAR(m.values()(0, 1), 0.088, 1e-15);
    EXPECT_EQ(m.choose_action(0), 1u);
    const Eigen::VectorXd p = m.action_distribution(0);
    EXPECT_DOUBLE_EQ(p(1), 1.0);
    EXPECT_DOUBLE_EQ(p(0), 0.0);
    // Untouched observation: a tie over all three actions.
    const Eigen::VectorXd q = m.action_distribution(1);
    EXPECT_DOUBLE_EQ(q(2), 1.0 / 3.0);
}

TEST(NumericBaseline, MPlus0PullsSilenceTowardZero)
{
    NumericBaseline m(1, 2, NumericVariant::m_plus_0, Rng(1));
    m.update(0, 0, Feedback::punish); // -0.2
    m.update(0, 0, Feedback::none);   // -0.2 - 0.2 (-0.2) = -0.16
    EXPECT_NEAR(m.values()(0, 0), -0.16, 1e-15);
    m.update(0, 1, Feedback::reward); // 0.2
    m.update(0, 1, Feedback::none);   // 0.16
    EXPECT_NEAR(m.values()(0, 1), 0.16, 1e-15);
    EXPECT_EQ(m.variant(), NumericVariant::m_plus_0);
}

TEST(NumericBaseline, ObserveExploreAndTies)
{
    NumericBaseline m(1, 4, NumericVariant::m_minus_0, Rng(5), 0.2, 0.0);
    std::set<ActionId> seen;
    for (int i = 0; i < 200; ++i) {
        seen.insert(m.choose_action(0));
    }
    EXPECT_EQ(seen.size(), 4u); // random tie-breaking
    m.observe(Transition{0, 2, 0, 0.0, false}, HumanInput{Feedback::reward, std::nullopt});
    EXPECT_DOUBLE_EQ(m.values()(0, 2), 0.2);
    for (int i = 0; i < 50; ++i) {
        EXPECT_EQ(m.choose_action(0), 2u);
    }
    NumericBaseline explorer(1, 4, NumericVariant::m_minus_0, Rng(5), 0.2, 1.0);
    explorer.update(0, 2, Feedback::reward);
    seen.clear();
    for (int i = 0; i < 200; ++i) {
        seen.insert(explorer.choose_action(0));
    }
    EXPECT_EQ(seen.size(), 4u);
    EXPECT_THROW(NumericBaseline(1, 4, NumericVariant::m_minus_0, Rng(1), 0.0), std::invalid_argument);
    EXPECT_THROW(m.update(1, 0, Feedback::none), std::invalid_argument);
}

} // namespace
} // namespace clicker::learner::bandit
