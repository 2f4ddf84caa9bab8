#include "server/metrics/block_metrics.hpp"
#include "server/metrics/map_task.hpp"
#include "server/metrics/strategy_estimate.hpp"

#include <gtest/gtest.h>

using namespace clicker::metrics;

// The paper's "first discovers an optimal policy": the first step whose MAP task is the target.
TEST(FirstOptimal, TheFirstStepWhoseMapTaskIsTheTarget)
{
    EXPECT_EQ(first_optimal_step({}), std::nullopt);
    EXPECT_EQ(first_optimal_step({false, false}), std::nullopt);
    EXPECT_EQ(first_optimal_step({true, false}), 0u); // lost again later: still discovered at 0
    EXPECT_EQ(first_optimal_step({true, true, true}), 0u);
    EXPECT_EQ(first_optimal_step({false, true, false, true, true}), 1u);
}

// The other reading: the step from which it stays the target to the end.
TEST(StableOptimal, TheFirstStepFromWhichTheMapTaskStaysTheTarget)
{
    EXPECT_EQ(stable_optimal_step({}), std::nullopt);
    EXPECT_EQ(stable_optimal_step({false, false}), std::nullopt);
    EXPECT_EQ(stable_optimal_step({true, false}), std::nullopt); // lost again at the end
    EXPECT_EQ(stable_optimal_step({true, true, true}), 0u);
    // Optimal at 1, lost at 2, optimal again from 3 on: the answer is 3.
    EXPECT_EQ(stable_optimal_step({false, true, false, true, true}), 3u);
}

// One tie rule for blocks.csv, simulate --table and the dashboard: the
// strict maximum. (simulate --table used to take the first task in key
// order among equals, so a tie counted as learned when the target's name
// sorted first.)
TEST(MapVerdict, StrictMaximumWithTiesReported)
{
    EXPECT_EQ(map_verdict(R"({"blue":0.6,"green":0.4})", "blue"), MapVerdict::target);
    EXPECT_EQ(map_verdict(R"({"blue":0.4,"green":0.6})", "blue"), MapVerdict::other);
    EXPECT_EQ(map_verdict(R"({"blue":0.5,"green":0.5})", "blue"), MapVerdict::tie); // "blue" sorts first: still a tie
    EXPECT_EQ(map_verdict(R"({"a":0.25,"blue":0.25,"c":0.5})", "blue"), MapVerdict::other);
    EXPECT_EQ(map_verdict(R"({"a":0.4,"blue":0.4,"c":0.2})", "blue"), MapVerdict::tie);
    EXPECT_EQ(map_verdict(R"({"blue":1})", "blue"), MapVerdict::target);
    EXPECT_EQ(map_verdict(R"({"green":1})", "blue"), MapVerdict::unknown); // the target is not a hypothesis
    EXPECT_EQ(map_verdict("not json", "blue"), MapVerdict::unknown);
    EXPECT_EQ(map_verdict("[0.5]", "blue"), MapVerdict::unknown);
    EXPECT_EQ(map_verdict("{}", "blue"), MapVerdict::unknown);
    // The fast reader and the full parser agree: spaces, exponents, escapes, non-numbers.
    EXPECT_EQ(map_verdict(R"( { "blue" : 6e-1 , "green" : 4E-1 } )", "blue"), MapVerdict::target);
    EXPECT_EQ(map_verdict(R"({"blue":0.6,"gr\"een":0.7})", "blue"), MapVerdict::other);
    EXPECT_EQ(map_verdict(R"({"b\u006cue":0.5,"green":0.5})", "blue"), MapVerdict::tie);
    EXPECT_EQ(map_verdict(R"({"blue":0.6,"green":null})", "blue"), MapVerdict::other);
    EXPECT_EQ(map_verdict(R"({"blue":0.6,"green":0.4} x)", "blue"), MapVerdict::unknown);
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
    EXPECT_EQ(m.first_optimal_step, 1u); // first discovered at step 1
    EXPECT_EQ(m.actions_to_optimal, 2u);
    EXPECT_EQ(m.wall_time_to_optimal_us, 500'000); // 1.5 s - 1.0 s
    EXPECT_EQ(m.stable_optimal_step, 3u); // kept from step 3 on
    EXPECT_EQ(m.actions_to_stable_optimal, 4u);
    EXPECT_EQ(m.wall_time_to_stable_optimal_us, 3'000'000); // 4.0 s - 1.0 s
    EXPECT_EQ(m.map_ties, 0u);
    EXPECT_EQ(m.explicit_feedback, 4u);
    EXPECT_EQ(m.explicit_feedback_fast, 2u);
    EXPECT_EQ(m.explicit_feedback_slow, 2u);
    EXPECT_EQ(m.fast_steps, 3u);
    EXPECT_EQ(m.slow_steps, 3u);

    const BlockMetrics untrained = block_metrics({{0, 500, 0, true}, {1, 500, 0, false, true}}, 1250);
    EXPECT_FALSE(untrained.trained);
    EXPECT_EQ(untrained.actions_to_optimal, 1u); // discovered at step 0, lost at step 1
    EXPECT_FALSE(untrained.actions_to_stable_optimal);
    EXPECT_FALSE(untrained.wall_time_to_stable_optimal_us);
    EXPECT_EQ(untrained.map_ties, 1u);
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
