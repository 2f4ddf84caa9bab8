#pragma once
// The study export behind both `clicker export` and the dashboard's
// downloads (one implementation, two doors): each file of export_files()
// (steps.csv, blocks.csv, participants.csv, responses.csv, events.csv,
// payments.csv, codebook.csv; docs/DATA.md) streamed from a read-only
// connection.
//
// For the dashboard (server/researcher):
//   write_export_file(db, *find_export_file("blocks.csv"), options, out, progress)
//       one file into a stream, from a read-only connection you opened;
//   export_study(db_file, out_dir, options, progress)
//       every file into a folder, from one snapshot;
//   block_summaries(db, options) in server/export/block_summary.hpp
//       the per-block metrics as values, for plots.
// Progress is (file, rows_done, rows_total), called every few thousand rows
// and at the end of each file, on the exporting thread. payments.csv is the
// only file with external IDs: offer it only where payments are made.

#include "server/export/export_file.hpp"

#include <cstddef>
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace SQLite {
class Database;
}

namespace clicker::exporting {

// Writes one file (header and rows). A file whose tables are missing from the
// database gets only its header. Cells are checked against their column types
// (std::runtime_error naming the column on a mismatch). Returns the rows.
std::size_t write_export_file(SQLite::Database& db, const ExportFile& file, const ExportOptions& options,
                              std::ostream& out, const Progress& progress = {});
// The same with only a study filter (every study when empty).
std::size_t write_export_file(SQLite::Database& db, const ExportFile& file, const std::optional<std::string>& study,
                              std::ostream& out, const Progress& progress = {});

// The columns of `file` for this database (its header row).
[[nodiscard]] std::vector<std::string> export_header(SQLite::Database& db, const ExportFile& file,
                                                     const ExportOptions& options);

struct WrittenFile {
    std::string name;
    std::filesystem::path path;
    std::size_t rows = 0;
};

// Every file of the export into out_dir, all from one read snapshot.
std::vector<WrittenFile> export_study(const std::filesystem::path& db_file, const std::filesystem::path& out_dir,
                                      const ExportOptions& options, const Progress& progress = {});
std::vector<WrittenFile> export_study(const std::filesystem::path& db_file, const std::filesystem::path& out_dir,
                                      const std::optional<std::string>& study, const Progress& progress = {});

} // namespace clicker::exporting
