#pragma once
// How many rows of a database mention a text (an id) in any column of any
// table: the withdrawal tests' proof that nothing of a participant is left.

#include <SQLiteCpp/Database.h>
#include <SQLiteCpp/Statement.h>

#include <string>
#include <vector>

namespace clicker::testing {

// Rows of `table` with `needle` in the text of any column.
inline long long rows_mentioning(SQLite::Database& db, const std::string& table, const std::string& needle)
{
    std::string where;
    SQLite::Statement cols(db, "SELECT name FROM pragma_table_info(?)");
    cols.bind(1, table);
    while (cols.executeStep()) {
        where += (where.empty() ? "" : " OR ") + std::string("instr(CAST(\"") + cols.getColumn(0).getString() +
                 "\" AS TEXT), ?1) > 0";
    }
    SQLite::Statement q(db, "SELECT COUNT(*) FROM \"" + table + "\" WHERE " + where);
    q.bind(1, needle);
    q.executeStep();
    return q.getColumn(0).getInt64();
}

inline std::vector<std::string> table_names(SQLite::Database& db)
{
    std::vector<std::string> out;
    SQLite::Statement q(db, "SELECT name FROM sqlite_schema WHERE type = 'table' AND name NOT LIKE 'sqlite_%'");
    while (q.executeStep()) {
        out.push_back(q.getColumn(0).getString());
    }
    return out;
}

// Rows of every table with `needle` in any column.
inline long long rows_mentioning_anywhere(SQLite::Database& db, const std::string& needle)
{
    long long n = 0;
    for (const auto& table : table_names(db)) {
        n += rows_mentioning(db, table, needle);
    }
    return n;
}

} // namespace clicker::testing
