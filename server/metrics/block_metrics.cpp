#include "server/metrics/block_metrics.hpp"

#include <algorithm>

namespace clicker::metrics {

std::optional<std::size_t> first_optimal_step(const std::vector<bool>& map_is_target)
{
    const auto it = std::find(map_is_target.begin(), map_is_target.end(), true);
    if (it == map_is_target.end()) {
        return std::nullopt;
    }
    return static_cast<std::size_t>(it - map_is_target.begin());
}

std::optional<std::size_t> stable_optimal_step(const std::vector<bool>& map_is_target)
{
    std::optional<std::size_t> first;
    // Walk back from the end while the MAP task is the target.
    for (std::size_t i = map_is_target.size(); i > 0 && map_is_target[i - 1]; --i) {
        first = i - 1;
    }
    return first;
}

BlockMetrics block_metrics(const std::vector<BlockStep>& steps, double fast_below_ms)
{
    BlockMetrics m;
    m.total_actions = steps.size();
    std::vector<bool> optimal;
    optimal.reserve(steps.size());
    for (const BlockStep& s : steps) {
        optimal.push_back(s.map_is_target);
        m.map_ties += s.map_tie ? 1 : 0;
        const bool fast = s.interval_ms < fast_below_ms;
        (fast ? m.fast_steps : m.slow_steps) += 1;
        if (s.feedback != 0) {
            ++m.explicit_feedback;
            (fast ? m.explicit_feedback_fast : m.explicit_feedback_slow) += 1;
        }
    }
    m.trained = !steps.empty() && steps.back().map_is_target;
    m.first_optimal_step = first_optimal_step(optimal);
    if (m.first_optimal_step) {
        m.actions_to_optimal = *m.first_optimal_step + 1;
        m.wall_time_to_optimal_us = steps[*m.first_optimal_step].sent_us - steps.front().sent_us;
    }
    m.stable_optimal_step = stable_optimal_step(optimal);
    if (m.stable_optimal_step) {
        m.actions_to_stable_optimal = *m.stable_optimal_step + 1;
        m.wall_time_to_stable_optimal_us = steps[*m.stable_optimal_step].sent_us - steps.front().sent_us;
    }
    return m;
}

} // namespace clicker::metrics
