#pragma once
// What the dashboard's plots are drawn from. The block metrics are the rows
// of blocks.csv itself, produced by the export code (server/export), so a
// plot and the downloaded file can never disagree (one implementation, two
// doors); the browser only groups and averages them. Likert answers are
// counted straight from the survey responses.
//
// Which plots a study gets follows from what it contains (see plot_kinds);
// a study needs no extra setting.

#include "server/export/export_file.hpp"
#include "server/study/study.hpp"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

namespace SQLite {
class Database;
}

namespace clicker::researcher {

// "speed": Peng et al. Figures 4-6, for a study with a goal_sabl training
//   block (a learner with a most likely task, trained at a step interval);
// "strategy": Loftin et al. Tables I-III, for a study with a Loftin learner
//   (contextual_sabl, isabl, m0, m+0);
// "assignment": Raza et al. Table 2, for a study with a Sokoban block, an
//   action-input block or a Q-shaping learner (q_sfra, q_sfaa);
// "likert": the answer distributions (Raza et al. Figures 7-11), for a study
//   with a Likert item that is not an attention check. In this order; a
//   study may get several, and none for a paper it does not replicate.
[[nodiscard]] std::vector<std::string> plot_kinds(const study::Study& study);

// An export file as JSON: {"file", "columns": [{"name","type","unit"}],
// "rows": [[...]]}, every cell typed by its column (integer, real and
// boolean as numbers, an empty cell as null), exactly the CSV's values.
[[nodiscard]] nlohmann::json export_table(SQLite::Database& db, const exporting::ExportFile& file,
                                          const exporting::ExportOptions& options);

// Per Likert item of `study_name` (in the served study's order when it is
// the served one): {"item","wording","points":[labels],"counts":{condition:[n per point]}}.
[[nodiscard]] nlohmann::json likert_distributions(SQLite::Database& db, const study::Study& served,
                                                  const std::string& study_name);

// Loftin et al. Table II: per condition, how many training blocks had each
// (first half, second half) strategy pair, by metrics::strategy_switch over
// the scored steps (the estimate blocks.csv uses, on each half):
// [{"condition","begin","end","blocks"}]. Blocks where a half has no class
// (no correct or no incorrect action in it) are left out.
[[nodiscard]] nlohmann::json strategy_switches(SQLite::Database& db, const std::string& study_name);

// Raza et al. Table 2, per condition and method (the block's learner, e.g.
// q_sfra, q_sfaa): training steps, feedbacks (reward and punish presses plus
// action suggestions) and of those the correct and the wrong ones (scored
// against the target task; unscored ones count in neither):
// [{"condition","method","steps","feedback","correct","wrong"}].
[[nodiscard]] nlohmann::json assignment_counts(SQLite::Database& db, const std::string& study_name);

} // namespace clicker::researcher
