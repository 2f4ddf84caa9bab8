#include "server/storage/database.hpp"

#include "server/storage/migrations.hpp"

#include <SQLiteCpp/Database.h>

#include <stdexcept>

namespace clicker::storage {

std::unique_ptr<SQLite::Database> open_database(const std::filesystem::path& file, Access access)
{
    try {
        int flags = SQLite::OPEN_READONLY;
        if (access == Access::read_write) {
            if (file.has_parent_path()) {
                std::filesystem::create_directories(file.parent_path());
            }
            flags = SQLite::OPEN_READWRITE | SQLite::OPEN_CREATE;
        } else if (!std::filesystem::exists(file)) {
            throw std::runtime_error("no such file");
        }
        auto db = std::make_unique<SQLite::Database>(file.string(), flags, 5000);
        db->exec("PRAGMA foreign_keys = ON");
        if (access == Access::read_write) {
            db->exec("PRAGMA journal_mode = WAL");
            db->exec("PRAGMA synchronous = NORMAL");
            apply_migrations(*db, embedded_migrations());
        }
        return db;
    } catch (const std::exception& e) {
        throw std::runtime_error("cannot open database " + file.string() + ": " + e.what());
    }
}

} // namespace clicker::storage
