#include "learner/shaping/action_table.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

using namespace clicker::learner;
using namespace clicker::learner::shaping;

TEST(ActionTable, AllActionsByDefault)
{
    const ActionTable t(3, 4);
    EXPECT_EQ(t.num_states(), 3u);
    EXPECT_EQ(t.num_actions(), 4u);
    EXPECT_EQ(t.actions(2), (std::vector<ActionId>{0, 1, 2, 3}));
    EXPECT_THROW((void)t.actions(3), std::invalid_argument);
}

TEST(ActionTable, ArgmaxAndMaxOnlyOverApplicable)
{
    const ActionTable t({{0, 1}, {2}}, 3);
    Eigen::VectorXd row(3);
    row << 0.5, 0.5, 9.0;
    EXPECT_EQ(t.argmax(0, row), (std::vector<ActionId>{0, 1}));
    EXPECT_DOUBLE_EQ(t.max(0, row), 0.5);
    row << 1.0, 2.0, -3.0;
    EXPECT_EQ(t.argmax(1, row), std::vector<ActionId>{2});
    EXPECT_DOUBLE_EQ(t.max(1, row), -3.0);
    EXPECT_TRUE(t.applicable(1, 2));
    EXPECT_FALSE(t.applicable(1, 0));
}

TEST(ActionTable, RejectsBadTables)
{
    EXPECT_THROW(ActionTable({}, 2), std::invalid_argument);
    EXPECT_THROW(ActionTable({{}}, 2), std::invalid_argument);
    EXPECT_THROW(ActionTable({{0, 2}}, 2), std::invalid_argument);
    EXPECT_THROW(ActionTable({{1, 1}}, 2), std::invalid_argument);
    EXPECT_THROW(ActionTable(2, 0), std::invalid_argument);
}

TEST(ActionTable, UniformPickCoversTheSet)
{
    Rng rng(3);
    const std::vector<ActionId> set{1, 3};
    int ones = 0;
    for (int i = 0; i < 1000; ++i) {
        const ActionId a = uniform_pick(set, rng);
        ASSERT_TRUE(a == 1 || a == 3);
        ones += a == 1 ? 1 : 0;
    }
    EXPECT_GT(ones, 400);
    EXPECT_LT(ones, 600);
    EXPECT_THROW((void)uniform_pick({}, rng), std::invalid_argument);
}
