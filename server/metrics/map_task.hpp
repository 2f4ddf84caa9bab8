#pragma once
// The one tie rule of the papers' MAP metrics (blocks.csv, simulate --table
// and the dashboard all read it from here): after a step, the target task is
// the learner's MAP task only when its probability in the stored task
// marginal (training_steps.beliefs, {"task": probability, ...}) is strictly
// greater than every other task's. Equal to the largest is a tie: not yet
// learned, but reported (blocks.csv map_ties), since the uniform prior is one.

#include <string_view>

namespace clicker::metrics {

enum class MapVerdict {
    target,  // the target is the strict maximum
    other,   // another task is more likely
    tie,     // the target shares the maximum with another task
    unknown, // not a marginal, or the target is not one of its tasks
};

[[nodiscard]] MapVerdict map_verdict(std::string_view beliefs_json, std::string_view target);

} // namespace clicker::metrics
