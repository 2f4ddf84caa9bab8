#pragma once
// `clicker export`: one CSV per table, streamed from a read-only connection
// (WAL lets it read a consistent snapshot while a study keeps writing).

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace clicker::exporting {

struct ExportedTable {
    std::string name;
    std::filesystem::path file;
    std::size_t rows = 0;
};

// Writes <out_dir>/<table>.csv for every table, rows in primary-key order,
// except external_ids (panel IDs: payments.csv only), the researcher tables
// (password hashes, session tokens) and participants.token (a credential).
// Rows of preview participants (migration 0013) are left out unless
// `include_preview`. Throws std::runtime_error naming the file that failed.
std::vector<ExportedTable> export_tables(const std::filesystem::path& db_file, const std::filesystem::path& out_dir,
                                         bool include_preview = false);

} // namespace clicker::exporting
