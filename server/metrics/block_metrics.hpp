#pragma once
// The need-for-speed block metrics (Peng et al. 2016, Figures 4-6) from a
// block's recorded steps.
//
// First optimal policy: the first step from which the learner's most likely
// task (its MAP policy) is the target task and stays so to the end of the
// block. "Actions to the first optimal policy" is that step's 1-based count
// (the number of actions taken until then, that step included); its wall
// time is the step's send time minus the block's first send time. A block
// whose last step is not optimal never reached it (empty).

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

namespace clicker::metrics {

struct BlockStep {
    std::int64_t sent_us = 0;      // when the step was shown
    double interval_ms = 0;        // the step's interval T from the speed model
    int feedback = 0;              // credited feedback (+1, -1, 0)
    bool map_is_target = false;    // after this step's update, the MAP task is the target
};

struct BlockMetrics {
    std::size_t total_actions = 0;
    bool trained = false; // accuracy: the MAP task is the target at the end of the block
    std::optional<std::size_t> first_optimal_step;    // 0-based index
    std::optional<std::size_t> actions_to_optimal;    // first_optimal_step + 1
    std::optional<std::int64_t> wall_time_to_optimal_us;
    std::size_t explicit_feedback = 0;
    std::size_t explicit_feedback_fast = 0; // on steps with interval_ms < fast_below_ms
    std::size_t explicit_feedback_slow = 0; // on the other steps
    std::size_t fast_steps = 0;
    std::size_t slow_steps = 0;
};

// The first index from which every entry is true, or empty.
[[nodiscard]] std::optional<std::size_t> first_optimal_step(const std::vector<bool>& map_is_target);

// fast_below_ms splits "fast" from "slow" steps (Figure 6); need-for-speed
// uses the middle of its 0.5-2.0 s range, 1250 ms.
[[nodiscard]] BlockMetrics block_metrics(const std::vector<BlockStep>& steps, double fast_below_ms);

} // namespace clicker::metrics
