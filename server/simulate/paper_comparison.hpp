#pragma once
// `clicker simulate --compare-paper`: the simulated trainers' statistics
// next to the paper's, so a researcher sees how human-like the pilot is.
// What to compare comes from the study's simulation.json ("compare", each
// entry with its source and tolerance); the simulated side is computed from
// the database by the export's own per-block metrics (blocks.csv), so a
// number here is the number a researcher would compute from the export.
//
// Kinds (docs/SIMULATE.md, "Compared with the paper"):
//   strategy_shares  Loftin et al. Tables I/III: the share of training blocks
//                    per strategy class ("shares": {class: share}; optional
//                    "min_accuracy": only blocks whose final policy accuracy
//                    reached it, as Table III);
//   trainer_error    Loftin et al. V.C: the mean per-block trainer error ("value");
//   feedback_rate    Raza et al. Table 2: inputs per scored step of a method's
//                    blocks ("method": the learner, e.g. q_sfra; "value");
//   correctness      Raza et al. Table 2: correct inputs among the scored ones;
//   correctness_gain the difference of two methods' correctness ("method",
//                    "minus"; "value", and "min": the least it must be);
//   per_step_rates   the 2015 logs (clicker fit-trainers): per-step rates over
//                    the scored steps of Cleanup blocks ("rates": {feedback,
//                    reward_if_right, punish_if_right, reward_if_wrong,
//                    punish_if_wrong}), each participant's own averaged
//                    ("average": "trainers", the default) or pooled ("steps").

#include <nlohmann/json.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace clicker::simulate {

struct ComparisonRow {
    std::string kind;
    std::string measure;            // e.g. "R+/P-", "q_sfra feedback rate", "reward_if_right"
    std::optional<double> paper;
    std::optional<double> simulated; // empty: nothing to measure it on (no such block)
    double tolerance = 0.0;          // |simulated - paper| allowed
    std::optional<double> minimum;   // or: simulated must be at least this
    std::size_t n = 0;               // blocks (or steps) the simulated value is over
    std::string source;
    [[nodiscard]] bool within() const;
};

// Throws std::runtime_error for a compare entry it cannot read, and
// SQLite::Exception when the database cannot be read.
[[nodiscard]] std::vector<ComparisonRow> compare_with_paper(const std::filesystem::path& db_file,
                                                            const std::string& study_name,
                                                            const nlohmann::json& compare);

// A Markdown table: measure, paper, simulated, difference, tolerance, within, n, source.
[[nodiscard]] std::string format_comparison(const std::vector<ComparisonRow>& rows);

} // namespace clicker::simulate
