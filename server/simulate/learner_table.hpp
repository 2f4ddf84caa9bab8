#pragma once
// The chase and Sokoban studies' table for `clicker simulate --table`: per
// domain and learner, over the ended `training` blocks, the mean steps, the
// chase agent's final policy accuracy (the share of the 12 arrivals its
// greedy policy chases away, the bonus rule's metric), Sokoban's wins and
// losses per block, the participant's inputs per block (presses, or
// suggestions with action input) and the share of them scored correct.
// Reads only; works on a simulated database and on a real one alike.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace clicker::simulate {

struct LearnerRow {
    std::string domain;  // chase or sokoban
    std::string learner; // the block's learner type
    int blocks = 0;
    double mean_steps = 0;
    std::optional<double> mean_accuracy; // chase
    std::optional<double> mean_wins;     // sokoban
    std::optional<double> mean_losses;
    double mean_inputs = 0;
    std::optional<double> correct_share; // of the scored presses and suggestions
};

// Throws SQLite::Exception if the database cannot be read.
[[nodiscard]] std::vector<LearnerRow> learner_table(const std::filesystem::path& db_file);

// A Markdown table of the rows.
[[nodiscard]] std::string format_learner_table(const std::vector<LearnerRow>& rows);

} // namespace clicker::simulate
