#pragma once
// The need-for-speed block metrics (Peng et al. 2016, Figures 4-6) from a
// block's recorded steps.
//
// "The time at which the agent first discovers an optimal policy" (the
// paper's footnote 4) has two readings, both reported:
//  * first_optimal_step: the first step after whose update the learner's
//    most likely task (its MAP policy) is the target task (the paper's words);
//  * stable_optimal_step: the first step from which it is the target and
//    stays so to the end of the block.
// "Actions to the first optimal policy" is a step's 1-based count (the
// actions taken until then, that step included); its wall time is the step's
// send time minus the block's first send time. A step counts as "MAP is the
// target" only when the target's probability is the strict maximum
// (metrics/map_task.hpp); a tie is not (and is counted in map_ties).

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

namespace clicker::metrics {

struct BlockStep {
    std::int64_t sent_us = 0;      // when the step was shown
    double interval_ms = 0;        // the step's interval T from the speed model
    int feedback = 0;              // credited feedback (+1, -1, 0)
    bool map_is_target = false;    // after this step's update, the target is the strict MAP task
    bool map_tie = false;          // ... the target shares the largest probability with another task
};

struct BlockMetrics {
    std::size_t total_actions = 0;
    bool trained = false; // accuracy: the MAP task is the target at the end of the block
    std::optional<std::size_t> first_optimal_step;    // 0-based index
    std::optional<std::size_t> actions_to_optimal;    // first_optimal_step + 1
    std::optional<std::int64_t> wall_time_to_optimal_us;
    std::optional<std::size_t> stable_optimal_step;   // 0-based index
    std::optional<std::size_t> actions_to_stable_optimal;
    std::optional<std::int64_t> wall_time_to_stable_optimal_us;
    std::size_t map_ties = 0; // steps after which the target tied for the largest probability
    std::size_t explicit_feedback = 0;
    std::size_t explicit_feedback_fast = 0; // on steps with interval_ms < fast_below_ms
    std::size_t explicit_feedback_slow = 0; // on the other steps
    std::size_t fast_steps = 0;
    std::size_t slow_steps = 0;
};

// The first index whose entry is true, or empty.
[[nodiscard]] std::optional<std::size_t> first_optimal_step(const std::vector<bool>& map_is_target);
// The first index from which every entry is true, or empty.
[[nodiscard]] std::optional<std::size_t> stable_optimal_step(const std::vector<bool>& map_is_target);

// fast_below_ms splits "fast" from "slow" steps (Figure 6); need-for-speed
// uses the middle of its 0.5-2.0 s range, 1250 ms.
[[nodiscard]] BlockMetrics block_metrics(const std::vector<BlockStep>& steps, double fast_below_ms);

} // namespace clicker::metrics
