#include "server/export/table_export.hpp"

#include "server/export/csv.hpp"
#include "server/storage/database.hpp"

#include <SQLiteCpp/Database.h>
#include <SQLiteCpp/Statement.h>
#include <SQLiteCpp/Transaction.h>

#include <fstream>
#include <stdexcept>

namespace clicker::exporting {

namespace {

// Double-quoted SQL identifier (table names come from sqlite_master).
std::string quote_identifier(const std::string& name)
{
    std::string q = "\"";
    for (char c : name) {
        q += c == '"' ? std::string("\"\"") : std::string(1, c);
    }
    return q + "\"";
}

// Tables never exported raw: external (panel) IDs belong in payments.csv
// only, and researcher accounts hold password hashes and session tokens.
bool withheld_table(const std::string& name)
{
    return name == "external_ids" || name.rfind("researcher", 0) == 0;
}

// The rows of a table that are not a preview participant's: by their
// participant_id or the session_id of their training sessions. Empty: every
// row (include_preview, a table of neither, or a database without previews).
std::string without_preview(SQLite::Database& db, const std::string& table, bool include_preview)
{
    if (include_preview) {
        return "";
    }
    SQLite::Statement has_preview(db, "SELECT 1 FROM pragma_table_info('participants') WHERE name = 'preview_cell'");
    if (!has_preview.executeStep()) {
        return "";
    }
    bool by_participant = false;
    bool by_session = false;
    SQLite::Statement info(db, "SELECT name FROM pragma_table_info(?)");
    info.bind(1, table);
    while (info.executeStep()) {
        by_participant = by_participant || info.getColumn(0).getString() == "participant_id";
        by_session = by_session || info.getColumn(0).getString() == "session_id";
    }
    const std::string previews = "SELECT participant_id FROM participants WHERE preview_cell IS NOT NULL";
    if (by_participant) {
        return " WHERE participant_id NOT IN (" + previews + ")";
    }
    if (by_session && db.tableExists("training_sessions")) {
        return " WHERE session_id NOT IN (SELECT session_id FROM training_sessions WHERE participant_id IN (" +
               previews + "))";
    }
    return "";
}

// Columns never exported raw: a participant's token is their cookie (a
// credential), not data.
bool withheld_column(const std::string& table, const std::string& column)
{
    return table == "participants" && column == "token";
}

std::vector<std::string> table_names(SQLite::Database& db)
{
    std::vector<std::string> names;
    SQLite::Statement q(db, "SELECT name FROM sqlite_schema WHERE type = 'table' AND name NOT LIKE 'sqlite_%' "
                            "ORDER BY name");
    while (q.executeStep()) {
        if (!withheld_table(q.getColumn(0).getString())) {
            names.push_back(q.getColumn(0).getString());
        }
    }
    return names;
}

// The table's columns in order, without the withheld ones.
std::string select_list(SQLite::Database& db, const std::string& table)
{
    SQLite::Statement info(db, "SELECT name FROM pragma_table_info(?) ORDER BY cid");
    info.bind(1, table);
    std::string list;
    while (info.executeStep()) {
        const std::string column = info.getColumn(0).getString();
        if (!withheld_column(table, column)) {
            list += (list.empty() ? "" : ", ") + quote_identifier(column);
        }
    }
    return list;
}

// "ORDER BY" the primary key columns (in key order), else by rowid.
std::string order_clause(SQLite::Database& db, const std::string& table)
{
    SQLite::Statement info(db, "SELECT name, pk FROM pragma_table_info(?) WHERE pk > 0 ORDER BY pk");
    info.bind(1, table);
    std::string order;
    while (info.executeStep()) {
        order += (order.empty() ? "" : ", ") + quote_identifier(info.getColumn(0).getString());
    }
    return order.empty() ? " ORDER BY rowid" : " ORDER BY " + order;
}

Cell cell_of(const SQLite::Column& column)
{
    if (column.isInteger()) {
        return Cell{static_cast<std::int64_t>(column.getInt64())};
    }
    if (column.isFloat()) {
        return Cell{column.getDouble()};
    }
    if (column.isNull()) {
        return Cell{Null{}};
    }
    return Cell{column.getString()};
}

} // namespace

std::vector<ExportedTable> export_tables(const std::filesystem::path& db_file, const std::filesystem::path& out_dir,
                                         bool include_preview)
{
    auto db = storage::open_database(db_file, storage::Access::read_only);
    std::filesystem::create_directories(out_dir);
    // One read transaction: every table comes from the same snapshot.
    db->exec("PRAGMA mmap_size = 1073741824"); // large scans read through a memory map
    SQLite::Transaction snapshot(*db, SQLite::TransactionBehavior::DEFERRED);
    std::vector<ExportedTable> exported;
    std::vector<char> buffer(1 << 20); // a large stream buffer: millions of short records
    for (const std::string& table : table_names(*db)) {
        ExportedTable result{table, out_dir / (table + ".csv"), 0};
        std::ofstream out;
        out.rdbuf()->pubsetbuf(buffer.data(), static_cast<std::streamsize>(buffer.size()));
        out.open(result.file, std::ios::binary | std::ios::trunc);
        if (!out) {
            throw std::runtime_error("cannot write " + result.file.string());
        }
        SQLite::Statement rows(*db, "SELECT " + select_list(*db, table) + " FROM " + quote_identifier(table) +
                                        without_preview(*db, table, include_preview) + order_clause(*db, table));
        CsvWriter csv(out);
        std::vector<std::string> header;
        for (int i = 0; i < rows.getColumnCount(); ++i) {
            header.emplace_back(rows.getColumnName(i));
        }
        csv.write_header(header);
        std::vector<Cell> cells(header.size());
        while (rows.executeStep()) {
            for (int i = 0; i < rows.getColumnCount(); ++i) {
                cells[static_cast<std::size_t>(i)] = cell_of(rows.getColumn(i));
            }
            csv.write_row(cells);
            ++result.rows;
        }
        out.flush();
        if (!out) {
            throw std::runtime_error("writing " + result.file.string() + " failed");
        }
        exported.push_back(std::move(result));
    }
    return exported;
}

} // namespace clicker::exporting
