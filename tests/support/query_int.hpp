#pragma once
// The integer in the first column of a query's first row (COUNT(*), SUM(...),
// a stored number), on an open database or on a file opened read-only.

#include <SQLiteCpp/Database.h>

#include <filesystem>
#include <string>

namespace clicker::testing {

inline int query_int(SQLite::Database& db, const std::string& sql) { return db.execAndGet(sql).getInt(); }

inline int query_int(const std::filesystem::path& db_file, const std::string& sql)
{
    SQLite::Database db(db_file.string(), SQLite::OPEN_READONLY);
    return query_int(db, sql);
}

} // namespace clicker::testing
