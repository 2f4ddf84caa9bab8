#pragma once
// What the simulated-study tests share: a fresh folder, a count query on the
// study's SQLite file, and the check that `clicker export` wrote every row of
// the tables a study fills.

#include <SQLiteCpp/Database.h>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace clicker::testing {

// An empty folder under the system temp dir, unique to this process.
[[nodiscard]] std::filesystem::path fresh_simulation_dir(const std::string& name);

[[nodiscard]] int count(SQLite::Database& db, const std::string& sql);

// Runs `clicker export` on `db_file` into dir/out and expects, for each of
// `tables`, a tables/<table>.csv with as many rows as the table holds (the
// export's "path: N rows" lines). The analysis files' row counts (steps.csv,
// blocks.csv, ...) go to `analysis` by file name. Uses GoogleTest assertions.
void expect_complete_export(const std::filesystem::path& db_file, const std::filesystem::path& dir,
                            const std::vector<std::string>& tables, std::map<std::string, int>& analysis);

} // namespace clicker::testing
