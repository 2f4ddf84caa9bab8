#pragma once
// A consistent copy of a live database (SQLite's online backup API), made
// while `clicker serve` keeps writing it, and checked before it counts.

#include <filesystem>
#include <string>

namespace clicker::storage {

struct BackupResult {
    std::filesystem::path file; // the finished copy
    int schema_version = 0;     // PRAGMA user_version of the copy
    std::uintmax_t bytes = 0;
};

// Copies `source` into `destination` (which must not exist) in one read
// transaction, so the copy is the database as of one commit. The copy is
// written beside the destination under a temporary name, switched to a
// rollback journal (one self-contained file), checked with integrity_check,
// flushed to disk and only then renamed to `destination`. Throws
// std::runtime_error with one line saying what failed; nothing is left at
// `destination` then.
BackupResult backup_database(const std::filesystem::path& source, const std::filesystem::path& destination);

// PRAGMA integrity_check of a database file, opened read-only: "ok", or the
// first problems SQLite reports.
[[nodiscard]] std::string integrity_check(const std::filesystem::path& file);

} // namespace clicker::storage
