#pragma once
// The need-for-speed table (Peng et al. 2016, Figure 4) from a database:
// per speed condition and environment, over the ended `training` Cleanup
// blocks, the training accuracy (the final MAP task is the target), the wall
// time and the actions to the first optimal policy (both readings), and the
// explicit feedback. Each block's numbers are its blocks.csv row
// (exporting::block_summaries, server/metrics/block_metrics.hpp), so the
// table and the export can never disagree. Reads only; works on a simulated
// database and on a real one alike.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace clicker::study {
struct Study;
}

namespace clicker::simulate {

struct MetricsRow {
    std::string condition;   // exporting::speed_condition ("constant 500 ms", "sigmoid 500-2000 ms [instructed]")
    std::string environment; // the command
    int blocks = 0;
    int trained = 0;                          // accuracy = trained / blocks
    int reached_optimal = 0;                  // blocks that have a first optimal policy
    std::optional<double> mean_seconds_to_optimal; // over those blocks
    std::optional<double> mean_actions_to_optimal;
    int reached_stable = 0;                   // blocks with a stable optimal policy
    std::optional<double> mean_seconds_to_stable;
    std::optional<double> mean_actions_to_stable;
    int ties = 0;                             // steps where the target tied for the MAP task
    double mean_actions = 0;                  // all actions of the block
    double mean_explicit_feedback = 0;        // credited reward/punish per block
};

// `study`: whose blocks (a block's target defaults to its environment's true task).
// Throws SQLite::Exception or std::runtime_error if the database cannot be read.
[[nodiscard]] std::vector<MetricsRow> metrics_table(const std::filesystem::path& db_file, const study::Study& study);

// A Markdown table of the rows.
[[nodiscard]] std::string format_metrics_table(const std::vector<MetricsRow>& rows);

} // namespace clicker::simulate
