#pragma once
// A database with the shipped 0001 schema plus migrations/0004_researchers.sql
// applied by the test itself (0004 joins CLICKER_MIGRATIONS once 0002 and
// 0003 exist).

#include "server/storage/database.hpp"

#include <SQLiteCpp/Database.h>

#include <fstream>
#include <memory>
#include <sstream>

namespace clicker::testing {

inline std::unique_ptr<SQLite::Database> researcher_db(const std::filesystem::path& file)
{
    auto db = storage::open_database(file, storage::Access::read_write);
    if (!db->tableExists("researchers")) {
        std::ifstream in(std::filesystem::path(CLICKER_SOURCE_DIR) / "migrations" / "0004_researchers.sql");
        std::stringstream sql;
        sql << in.rdbuf();
        db->exec(sql.str());
    }
    return db;
}

} // namespace clicker::testing
