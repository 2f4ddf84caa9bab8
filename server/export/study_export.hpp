#pragma once
// The study export behind both `clicker export` and the dashboard's
// downloads (one implementation, two doors): each file of export_files()
// streamed row by row from a read-only connection, plus codebook.csv.

#include "server/export/export_file.hpp"

#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace SQLite {
class Database;
}

namespace clicker::exporting {

// Called every few thousand rows and at the end of each file.
using Progress = std::function<void(const std::string& file, std::size_t rows_done)>;

// Writes one file (header and rows). A file whose tables are missing from the
// database gets only its header. Checks every cell against its column type
// (an integer column never carries text) and throws std::runtime_error
// naming the column on a mismatch. Returns the number of rows.
std::size_t write_export_file(SQLite::Database& db, const ExportFile& file, const std::optional<std::string>& study,
                              std::ostream& out, const Progress& progress = {});

// codebook.csv: one row per column of every file (itself included).
std::size_t write_codebook(std::ostream& out);

struct WrittenFile {
    std::string name;
    std::filesystem::path path;
    std::size_t rows = 0;
};

// Every file of the export into out_dir, all from one read snapshot.
std::vector<WrittenFile> export_study(const std::filesystem::path& db_file, const std::filesystem::path& out_dir,
                                      const std::optional<std::string>& study, const Progress& progress = {});

} // namespace clicker::exporting
