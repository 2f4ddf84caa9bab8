#pragma once
// Opening Clicker's SQLite file with the settings every connection needs.

#include <filesystem>
#include <memory>

namespace SQLite {
class Database;
}

namespace clicker::storage {

enum class Access { read_write, read_only };

// Opens (creating parent folders and the file for read_write) and sets:
// WAL journal, synchronous=NORMAL (durable across an application crash,
// see docs/ARCHITECTURE.md), foreign_keys=ON, busy_timeout=5000 ms.
// read_write also applies pending migrations. Throws std::runtime_error with
// a message naming the file on any failure.
[[nodiscard]] std::unique_ptr<SQLite::Database> open_database(const std::filesystem::path& file, Access access);

} // namespace clicker::storage
