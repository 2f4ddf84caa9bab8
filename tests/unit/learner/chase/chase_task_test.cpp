#include "learner/chase/chase_task.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <stdexcept>

namespace clicker::learner::chase {
namespace {

TEST(ChaseTask, NumberingIsEdgeMajor)
{
    EXPECT_EQ(num_observations, 12u);
    EXPECT_EQ(observation(Edge::north, 0), 0u);
    EXPECT_EQ(observation(Edge::south, 2), 5u);
    EXPECT_EQ(observation(Edge::east, 1), 7u);
    EXPECT_EQ(observation(Edge::west, 2), 11u);
    EXPECT_EQ(arrival_edge(8), Edge::east);
    EXPECT_EQ(arrival_point(8), 2u);
    EXPECT_THROW((void)observation(Edge::north, 3), std::invalid_argument);
    EXPECT_THROW((void)arrival_edge(12), std::invalid_argument);
    EXPECT_THROW((void)action_edge(4), std::invalid_argument);
}

TEST(ChaseTask, TargetPolicyIsChasingAway)
{
    const std::vector<ActionId> expected{0, 0, 0, 1, 1, 1, 2, 2, 2, 3, 3, 3};
    EXPECT_EQ(target_policy(), expected);
    for (StateId o = 0; o < num_observations; ++o) {
        for (ActionId a = 0; a < num_actions; ++a) {
            EXPECT_EQ(chases_away(o, a), a == expected[o]);
            EXPECT_EQ(ChaseTask::is_right(o, a), a == expected[o]);
        }
    }
    EXPECT_TRUE(chases_away(observation(Edge::west, 1), action_toward(Edge::west)));
    EXPECT_FALSE(chases_away(observation(Edge::west, 1), action_toward(Edge::east)));
}

TEST(ChaseTask, StepRecordsTheTransitionAndDrawsTheNextArrival)
{
    ChaseTask task(Rng(5));
    const StateId first = task.current();
    const Transition t = task.step(2);
    EXPECT_EQ(t.state, first);
    EXPECT_EQ(t.action, 2u);
    EXPECT_EQ(t.next_state, task.current());
    EXPECT_FALSE(t.terminal);
    EXPECT_THROW((void)task.step(4), std::invalid_argument);
}

TEST(ChaseTask, ArrivalsAreUniformAndSeeded)
{
    ChaseTask a(Rng(42));
    ChaseTask b(Rng(42));
    constexpr int n = 120000;
    std::array<int, num_observations> counts{};
    for (int i = 0; i < n; ++i) {
        ++counts[a.current()];
        EXPECT_EQ(a.current(), b.current());
        (void)a.step(0);
        (void)b.step(1);
    }
    // Binomial(n, 1/12): sd = sqrt(n p (1-p)) ~ 95.7; allow 5 sd.
    const double p = 1.0 / 12.0;
    const double sd = std::sqrt(n * p * (1 - p));
    for (int c : counts) {
        EXPECT_NEAR(c, n * p, 5 * sd);
    }
}

} // namespace
} // namespace clicker::learner::chase
