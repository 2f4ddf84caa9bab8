#include "server/storage/migrations.hpp"

#include <SQLiteCpp/Database.h>
#include <SQLiteCpp/Transaction.h>

#include <stdexcept>

namespace clicker::storage {

int schema_version(SQLite::Database& db)
{
    return db.execAndGet("PRAGMA user_version").getInt();
}

int apply_migrations(SQLite::Database& db, const std::vector<Migration>& migrations)
{
    for (std::size_t i = 0; i < migrations.size(); ++i) {
        if (migrations[i].version != static_cast<int>(i) + 1) {
            throw std::runtime_error("migrations must be numbered 1, 2, 3, ... without gaps; found " +
                                     migrations[i].name + " at position " + std::to_string(i + 1));
        }
    }
    const int current = schema_version(db);
    const int latest = static_cast<int>(migrations.size());
    if (current > latest) {
        throw std::runtime_error("the database has schema version " + std::to_string(current) +
                                 " but this clicker knows only up to " + std::to_string(latest) +
                                 "; use a newer clicker");
    }
    int applied = 0;
    for (const Migration& m : migrations) {
        if (m.version <= current) {
            continue;
        }
        try {
            SQLite::Transaction tx(db);
            db.exec(m.sql);
            // PRAGMA takes no bound parameters; the version is an int we own.
            db.exec("PRAGMA user_version = " + std::to_string(m.version));
            tx.commit();
        } catch (const std::exception& e) {
            throw std::runtime_error("migration " + m.name + " failed: " + e.what());
        }
        ++applied;
    }
    return applied;
}

} // namespace clicker::storage
