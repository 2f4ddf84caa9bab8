#pragma once
// The need-for-speed table (Peng et al. 2016, Figure 4) from a database:
// per condition and environment, over the ended `training` blocks, the
// training accuracy (the final MAP task is the target), the wall time and
// the actions to the first optimal policy, and the explicit feedback
// (server/metrics/block_metrics.hpp defines each). Reads only; works on a
// simulated database and on a real one alike.

#include "learner/cleanup/layout_json.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace clicker::simulate {

struct MetricsRow {
    std::string condition;   // the block's speed ("constant 500 ms", "sigmoid 500-2000 ms [instructed]")
    std::string environment; // the command
    int blocks = 0;
    int trained = 0;                          // accuracy = trained / blocks
    int reached_optimal = 0;                  // blocks that have a first optimal policy
    std::optional<double> mean_seconds_to_optimal; // over those blocks
    std::optional<double> mean_actions_to_optimal;
    double mean_actions = 0;                  // all actions of the block
    double mean_explicit_feedback = 0;        // credited reward/punish per block
};

// `environments` are the study's (a block's target defaults to its environment's true task).
// Throws SQLite::Exception or std::runtime_error if the database cannot be read.
[[nodiscard]] std::vector<MetricsRow> metrics_table(const std::filesystem::path& db_file,
                                                    const std::vector<learner::cleanup::Environment>& environments);

// A Markdown table of the rows.
[[nodiscard]] std::string format_metrics_table(const std::vector<MetricsRow>& rows);

} // namespace clicker::simulate
