#pragma once
// Schema migrations: numbered SQL files from migrations/, embedded in the
// binary at build time so a server always carries the schema it expects.
// Each runs in its own transaction that ends by setting PRAGMA user_version.

#include <string>
#include <vector>

namespace SQLite {
class Database;
}

namespace clicker::storage {

struct Migration {
    int version = 0;   // the NNNN of NNNN_name.sql; contiguous from 1
    std::string name;  // file name, for messages
    std::string sql;
};

// The migrations compiled into this binary, in order.
[[nodiscard]] const std::vector<Migration>& embedded_migrations();

// Applies every migration newer than the database's user_version, in order.
// Returns the number applied. Throws std::runtime_error (leaving the database
// at the last fully applied version) if a migration fails, the list has a
// gap, or the database is newer than this binary.
int apply_migrations(SQLite::Database& db, const std::vector<Migration>& migrations);

// PRAGMA user_version.
[[nodiscard]] int schema_version(SQLite::Database& db);

} // namespace clicker::storage
