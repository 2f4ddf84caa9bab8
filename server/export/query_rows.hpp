#pragma once
// Helpers shared by the export files that come straight from one SELECT:
// table checks, typed cells (an integer column never carries text) and the
// row loop with progress.

#include "server/export/csv.hpp"
#include "server/export/export_file.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace SQLite {
class Column;
class Database;
class Statement;
} // namespace SQLite

namespace clicker::exporting {

// Whether every table exists.
[[nodiscard]] bool has_tables(SQLite::Database& db, const std::vector<std::string>& tables);

// The cell of a result column checked against its documented type; throws
// std::runtime_error naming the file and column on a mismatch.
[[nodiscard]] Cell typed_cell(const SQLite::Column& column, const ColumnSpec& spec, const std::string& file);

// Steps `rows` to the end, one CSV record per result row.
std::size_t write_query_rows(SQLite::Statement& rows, const std::vector<ColumnSpec>& columns, const std::string& file,
                             CsvWriter& csv, ProgressCounter& counter);

// ?1 of the file queries: the study name, or NULL for every study.
void bind_study(SQLite::Statement& query, const ExportOptions& options);

// The participants a file keeps, as SQL over the participants row `alias`:
// ?1's study (bind_study), and no preview participant unless
// options.include_preview (a database from before migration 0013 has none).
[[nodiscard]] std::string participant_match(SQLite::Database& db, const ExportOptions& options, const std::string& alias);

// The single integer a COUNT query returns (0 when none).
[[nodiscard]] std::size_t count_of(SQLite::Statement& query);

} // namespace clicker::exporting
