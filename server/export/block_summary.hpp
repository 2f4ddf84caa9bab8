#pragma once
// The papers' per-block metrics read from the database: the one
// implementation behind blocks.csv and the dashboard's plots.
//
// For the dashboard (server/researcher): call
//   exporting::block_summaries(db, options)            every block of a study, or
//   exporting::summarise_block(db, block, options)     one block (from load_training_blocks)
// on a read-only connection, on the pool (never on an I/O thread).
//
// MAP task: after a step, the most likely task of the learner's stored task
// marginal (training_steps.beliefs), by the one tie rule of
// metrics/map_task.hpp (strict maximum; ties counted). Blocks whose
// learner stores no marginal, or whose target task is unknown, get empty MAP
// metrics (trained, first optimal step, actions and wall time to it).

#include "server/export/export_file.hpp"
#include "server/export/training_blocks.hpp"
#include "server/metrics/block_metrics.hpp"
#include "server/metrics/strategy_estimate.hpp"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace SQLite {
class Database;
}

namespace clicker::exporting {

struct BlockSummary {
    TrainingBlock block;
    metrics::BlockMetrics metrics;   // counts always; MAP fields only when map_known
    bool map_known = false;          // every step has a marginal and the target task is known
    std::size_t scored_actions = 0;  // steps with `optimal` set
    std::size_t optimal_actions = 0; // of those, optimal ones
    std::size_t reward_presses = 0;
    std::size_t punish_presses = 0;
    std::size_t correct_presses = 0; // training_feedback.correct = 1 (Raza et al. Table 2)
    std::size_t wrong_presses = 0;   // training_feedback.correct = 0
    std::size_t suggestions = 0;     // action suggestions (SfAA)
    std::size_t correct_suggestions = 0;
    std::size_t wrong_suggestions = 0;
    // Loftin et al. 2014 over the scored steps (action_correct = optimal).
    metrics::StrategyEstimate strategy;
    // Loftin et al. Table II: the estimate over the first and the second half.
    metrics::StrategySwitch halves;
};

[[nodiscard]] BlockSummary summarise_block(SQLite::Database& db, const TrainingBlock& block,
                                           const ExportOptions& options);

// Every block of options.study (or all), in load_training_blocks order;
// empty on a database without the training tables.
[[nodiscard]] std::vector<BlockSummary> block_summaries(SQLite::Database& db, const ExportOptions& options);

} // namespace clicker::exporting
