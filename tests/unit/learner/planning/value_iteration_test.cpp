#include "learner/cleanup/ascii_map.hpp"
#include "learner/cleanup/goal_task.hpp"
#include "learner/planning/exact_planner.hpp"
#include "learner/planning/value_iteration.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>

namespace clicker::learner::planning {
namespace {

using SparseRow = Eigen::SparseMatrix<double, Eigen::RowMajor>;

SparseRow matrix(Eigen::Index n, const std::vector<Eigen::Triplet<double>>& entries)
{
    SparseRow m(n, n);
    m.setFromTriplets(entries.begin(), entries.end());
    return m;
}

// Two states, two actions, gamma 0.5:
//   s0: a0 stays with reward 1; a1 goes to s0 or s1 (1/2 each), reward 0.
//   s1: a0 stays with reward 2; a1 goes to s0, reward 0.
// By hand: V1 = 2 / (1 - 0.5) = 4. V0 = max(1 + V0/2, (V0 + V1)/4) = 2.
// Q(s0,a1) = 0.5 * (0.5 * 2 + 0.5 * 4) = 1.5, Q(s1,a1) = 0.5 * 2 = 1.
TEST(ValueIteration, SmallHandCheckedMdp)
{
    Mdp m;
    m.transitions.push_back(matrix(2, {{0, 0, 1.0}, {1, 1, 1.0}}));
    m.transitions.push_back(matrix(2, {{0, 0, 0.5}, {0, 1, 0.5}, {1, 0, 1.0}}));
    m.rewards = Eigen::MatrixXd::Zero(2, 2);
    m.rewards(0, 0) = 1.0;
    m.rewards(1, 0) = 2.0;
    const auto r = value_iteration(m, {0.5, 1e-13, 10000});
    ASSERT_TRUE(r.converged);
    EXPECT_NEAR(r.values(0), 2.0, 1e-12);
    EXPECT_NEAR(r.values(1), 4.0, 1e-12);
    EXPECT_NEAR(r.q(0, 0), 2.0, 1e-12);
    EXPECT_NEAR(r.q(0, 1), 1.5, 1e-12);
    EXPECT_NEAR(r.q(1, 0), 4.0, 1e-12);
    EXPECT_NEAR(r.q(1, 1), 1.0, 1e-12);
    EXPECT_GT(r.sweeps, 1U);
}

// A chain s0 -> s1 -> s2 (terminal), reward -1 per step; a1 is available in
// s0 only and jumps to s2 at cost 5. gamma = 1: V = (-2, -1, 0) with a0;
// Q(s0, a1) = -5; Q(s1, a1) = -inf.
TEST(ValueIteration, UnavailableActionsAndTerminalStates)
{
    Mdp m;
    m.transitions.push_back(matrix(3, {{0, 1, 1.0}, {1, 2, 1.0}, {2, 2, 1.0}}));
    m.transitions.push_back(matrix(3, {{0, 2, 1.0}}));
    m.rewards = Eigen::MatrixXd::Constant(3, 2, -1.0);
    m.rewards(0, 1) = -5.0;
    m.terminal = {false, false, true};
    const auto r = value_iteration(m, {1.0, 1e-12, 100});
    ASSERT_TRUE(r.converged);
    EXPECT_DOUBLE_EQ(r.values(0), -2.0);
    EXPECT_DOUBLE_EQ(r.values(1), -1.0);
    EXPECT_DOUBLE_EQ(r.values(2), 0.0);
    EXPECT_DOUBLE_EQ(r.q(0, 1), -5.0);
    EXPECT_EQ(r.q(1, 1), -std::numeric_limits<double>::infinity());
    EXPECT_LE(r.sweeps, 4U);
}

TEST(ValueIteration, RejectsBadInput)
{
    Mdp m;
    m.transitions.push_back(matrix(2, {{0, 0, 0.7}, {1, 1, 1.0}})); // row 0 sums to 0.7
    m.rewards = Eigen::MatrixXd::Zero(2, 1);
    EXPECT_THROW((void)value_iteration(m), std::invalid_argument);
    m.transitions[0] = matrix(2, {{0, 0, 1.0}, {1, 1, 1.0}});
    EXPECT_NO_THROW((void)value_iteration(m));
    EXPECT_THROW((void)value_iteration(m, {1.5, 1e-9, 10}), std::invalid_argument);
    EXPECT_THROW((void)value_iteration(m, {0.9, 0.0, 10}), std::invalid_argument);
    m.rewards = Eigen::MatrixXd::Zero(2, 2);
    EXPECT_THROW((void)value_iteration(m), std::invalid_argument);
    // Not converged within the sweep budget: reported, not hidden.
    m.rewards = Eigen::MatrixXd::Ones(2, 1);
    const auto r = value_iteration(m, {0.99, 1e-12, 3});
    EXPECT_FALSE(r.converged);
    EXPECT_EQ(r.sweeps, 3U);
}

// On a goal task with reward -1 per step and goal states terminal, value
// iteration must give V(s) = -(1 - gamma^d) / (1 - gamma) for the BFS
// distance d, and its greedy actions must be the planner's optimal set.
TEST(ValueIteration, AgreesWithTheBreadthFirstDistances)
{
    const cleanup::Layout layout = cleanup::layout_from_ascii({"#######", //
                                                                "#bbbbb#", //
                                                                "###+###", //
                                                                "#rA0rr#", //
                                                                "#rrrrr#", //
                                                                "#######"},
                                                               "br");
    auto space = std::make_shared<const cleanup::StateSpace>(cleanup::CleanupWorld(layout));
    const ExactPlanner planner(space, cleanup::GoalTask::parse(layout, "blockInRoom(block0, room0)"));
    const double gamma = 0.9;
    const Mdp m = cleanup_mdp(
        *space, [](StateId, ActionId, StateId) { return -1.0; },
        [&](StateId s) { return planner.is_goal(s); });
    const auto r = value_iteration(m, {gamma, 1e-12, 100000});
    ASSERT_TRUE(r.converged);
    std::size_t checked = 0;
    for (StateId s = 0; s < space->size(); ++s) {
        const std::uint32_t d = planner.distance(s);
        ASSERT_NE(d, ExactPlanner::unreachable);
        const double expected = -(1.0 - std::pow(gamma, static_cast<double>(d))) / (1.0 - gamma);
        ASSERT_NEAR(r.values(static_cast<Eigen::Index>(s)), expected, 1e-9) << s;
        if (d > 0) {
            const double best = r.q.row(static_cast<Eigen::Index>(s)).maxCoeff();
            std::uint8_t greedy = 0;
            for (ActionId a = 0; a < cleanup::num_actions; ++a) {
                if (r.q(static_cast<Eigen::Index>(s), static_cast<Eigen::Index>(a)) >= best - 1e-9) {
                    greedy = static_cast<std::uint8_t>(greedy | (1U << a));
                }
            }
            ASSERT_EQ(greedy, planner.optimal_mask(s)) << s;
            ++checked;
        }
    }
    EXPECT_GT(checked, 100U);
}

} // namespace
} // namespace clicker::learner::planning
