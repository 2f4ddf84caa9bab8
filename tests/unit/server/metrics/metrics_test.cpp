#include "server/metrics/block_metrics.hpp"
#include "server/metrics/strategy_estimate.hpp"

#include <gtest/gtest.h>

using namespace clicker::metrics;

TEST(FirstOptimal, TheFirstStepFromWhichTheMapTaskStaysTheTarget)
{
    EXPECT_EQ(first_optimal_step({}), std::nullopt);
    EXPECT_EQ(first_optimal_step({false, false}), std::nullopt);
    EXPECT_EQ(first_optimal_step({true, false}), std::nullopt); // lost again at the end
    EXPECT_EQ(first_optimal_step({true, true, true}), 0u);
    // Optimal at 1, lost at 2, optimal again from 3 on: the answer is 3.
    EXPECT_EQ(first_optimal_step({false, true, false, true, true}), 3u);
}

TEST(BlockMetrics, HandComputedBlock)
{
    // Six steps; intervals 500/2000 ms alternate; MAP is target from step 3 on
    // (it was briefly at step 1). Feedback on steps 0 (fast), 1 (slow), 2 (fast), 5 (slow).
    const std::vector<BlockStep> steps{
        {1'000'000, 500, 1, false}, {1'500'000, 2000, -1, true}, {3'500'000, 500, 1, false},
        {4'000'000, 2000, 0, true}, {6'000'000, 500, 0, true},   {6'500'000, 2000, 1, true},
    };
    const BlockMetrics m = block_metrics(steps, 1250);
    EXPECT_EQ(m.total_actions, 6u);
    EXPECT_TRUE(m.trained);
    EXPECT_EQ(m.first_optimal_step, 3u);
    EXPECT_EQ(m.actions_to_optimal, 4u);
    EXPECT_EQ(m.wall_time_to_optimal_us, 3'000'000); // 4.0 s - 1.0 s
    EXPECT_EQ(m.explicit_feedback, 4u);
    EXPECT_EQ(m.explicit_feedback_fast, 2u);
    EXPECT_EQ(m.explicit_feedback_slow, 2u);
    EXPECT_EQ(m.fast_steps, 3u);
    EXPECT_EQ(m.slow_steps, 3u);

    const BlockMetrics untrained = block_metrics({{0, 500, 0, true}, {1, 500, 0, false}}, 1250);
    EXPECT_FALSE(untrained.trained);
    EXPECT_FALSE(untrained.actions_to_optimal);
    EXPECT_FALSE(untrained.wall_time_to_optimal_us);
    EXPECT_FALSE(block_metrics({}, 1250).trained);
}

TEST(StrategyEstimate, LoftinFractionsClassAndError)
{
    // 4 correct actions: rewarded, rewarded, silent, punished (an error).
    // 4 incorrect actions: silent, silent, silent, punished.
    // mu+ = 1/4 (R+), mu- = 3/4 (P-), error = 1 wrong of 4 explicit = 0.25.
    const std::vector<JudgedStep> steps{{true, 1},   {true, 1},   {true, 0},   {true, -1},
                                        {false, 0},  {false, 0},  {false, 0},  {false, -1}};
    const StrategyEstimate e = estimate_strategy(steps);
    EXPECT_EQ(e.correct_actions, 4u);
    EXPECT_EQ(e.incorrect_actions, 4u);
    EXPECT_EQ(e.explicit_feedback, 4u);
    EXPECT_DOUBLE_EQ(*e.mu_plus, 0.25);
    EXPECT_DOUBLE_EQ(*e.mu_minus, 0.75);
    EXPECT_DOUBLE_EQ(*e.error, 0.25);
    EXPECT_EQ(e.strategy, "R+/P-");

    // The 1/2 rule: exactly 0.5 is not "less than 1/2", so R- and P-.
    const StrategyEstimate half = estimate_strategy({{true, 1}, {true, 0}, {false, -1}, {false, 0}});
    EXPECT_EQ(half.strategy, "R-/P-");
    EXPECT_EQ(estimate_strategy({{true, 1}, {false, -1}}).strategy, "R+/P+");
    EXPECT_EQ(estimate_strategy({{true, 0}, {false, -1}}).strategy, "R-/P+");
    // No incorrect action: mu- undefined, no class; no feedback: no error.
    const StrategyEstimate none = estimate_strategy({{true, 0}});
    EXPECT_FALSE(none.mu_minus);
    EXPECT_FALSE(none.error);
    EXPECT_TRUE(none.strategy.empty());
}

TEST(StrategyEstimate, SwitchCompareHalves)
{
    // First half R+/P- (reward correct, ignore incorrect), second half R+/P+.
    const std::vector<JudgedStep> steps{{true, 1}, {false, 0}, {true, 1}, {false, 0}, {true, 1}, {false, -1},
                                        {true, 1}, {false, -1}};
    const StrategySwitch s = strategy_switch(steps);
    EXPECT_EQ(s.begin.strategy, "R+/P-");
    EXPECT_EQ(s.end.strategy, "R+/P+");
    EXPECT_EQ(s.begin.correct_actions + s.end.correct_actions, 4u);
}

TEST(BlockMetrics, FastMeansStrictlyBelowTheThresholdInFractionalMs)
{
    // Intervals from a speed model are real: 1249.5 ms is fast, 1250 ms and 1250.5 ms are slow.
    const BlockMetrics m = block_metrics({{0, 1249.5, 1, false}, {1, 1250.0, -1, false}, {2, 1250.5, 0, true}}, 1250.0);
    EXPECT_EQ(m.fast_steps, 1u);
    EXPECT_EQ(m.slow_steps, 2u);
    EXPECT_EQ(m.explicit_feedback_fast, 1u);
    EXPECT_EQ(m.explicit_feedback_slow, 1u);
    EXPECT_EQ(m.actions_to_optimal, 3u);
    EXPECT_EQ(m.wall_time_to_optimal_us, 2);
}
