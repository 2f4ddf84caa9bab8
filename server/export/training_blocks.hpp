#pragma once
// The training blocks (one training_sessions row each) of an export with
// what the per-step and per-block files repeat on every row: the
// participant's study and condition, the block's place in the flow, what the
// block ran (environment, learner, speed model, target task) and the
// session's clock offset.

#include "server/export/export_file.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace SQLite {
class Database;
}

namespace clicker::exporting {

struct TrainingBlock {
    std::string session_id;
    std::string participant_id;
    std::optional<std::string> study;     // empty only when the participant row is missing
    std::optional<std::string> condition; // the between-subjects cell's label
    std::optional<std::string> phase_id;  // from phase_results, once the phase was submitted
    std::int64_t phase_index = 0;
    std::int64_t attempt = 0;
    std::int64_t block_number = 0; // 1-based rank of phase_index among the participant's blocks
    std::string phase_type;
    std::optional<std::string> environment;
    std::optional<std::string> learner;
    std::optional<std::string> speed_model;
    std::string speed_condition; // speed_condition() of the block and the participant's cell
    std::optional<std::string> target_task; // block JSON target_task, else ExportOptions::target_tasks
    // Page clock minus server time line (ms) of the session's clock sample
    // with the shortest round trip; empty when the page never answered a ping.
    std::optional<double> clock_offset_ms;
    std::int64_t created_us = 0;
    std::optional<std::int64_t> ended_us;
    std::optional<std::string> stop_reason;
    std::optional<std::int64_t> passed;
};

// The tables every training export needs (migrations 0002, 0003 and 0005).
[[nodiscard]] const std::vector<std::string>& training_tables();

// The speed a block ran at, as the papers' figures group blocks (Peng et al.
// Figure 4: constant fast, constant slow, adaptive): "constant 500 ms",
// "sigmoid 500-2000 ms", and for an adaptive speed the level of the
// participant's `adaptive` factor when the cell has one (need-for-speed's
// with or without the speed instructions, Figure 6): "sigmoid 500-2000 ms
// [instructed]". Empty when the block has no speed.
[[nodiscard]] std::string speed_condition(const nlohmann::json& block, const std::string& cell_label);

// Every block of the selected study, ordered by participant, phase, attempt.
[[nodiscard]] std::vector<TrainingBlock> load_training_blocks(SQLite::Database& db, const ExportOptions& options);

} // namespace clicker::exporting
