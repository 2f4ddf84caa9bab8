#pragma once
// What the simulated-study tests share: a fresh folder, a count query on the
// study's SQLite file, and the check that `clicker export` wrote every row of
// the tables a study fills.

#include "server/simulate/simulation_config.hpp"
#include "support/query_int.hpp"

#include <SQLiteCpp/Database.h>

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace clicker::testing {

// A run of the shipped study studies/<study> into `db_file` with the study's
// own trainers (its simulation.json over the defaults), as clicker simulate runs it.
[[nodiscard]] simulate::SimulationConfig shipped_study(const std::string& study, const std::filesystem::path& db_file,
                                                       int participants, std::uint64_t seed);

// Runs `clicker export` on `db_file` into dir/out and expects, for each of
// `tables`, a tables/<table>.csv with as many rows as the table holds (the
// export's "path: N rows" lines). The analysis files' row counts (steps.csv,
// blocks.csv, ...) go to `analysis` by file name. Uses GoogleTest assertions.
// Every comparison of the study's simulation.json ("compare") holds on the
// run in `db_file` (GoogleTest expectations, one per row, printing the table).
void expect_paper_statistics(const simulate::SimulationConfig& c, const std::string& study_name);

void expect_complete_export(const std::filesystem::path& db_file, const std::filesystem::path& dir,
                            const std::vector<std::string>& tables, std::map<std::string, int>& analysis);

} // namespace clicker::testing
