#include "server/export/query_rows.hpp"

#include <SQLiteCpp/Database.h>
#include <SQLiteCpp/Statement.h>

#include <stdexcept>

namespace clicker::exporting {

bool has_tables(SQLite::Database& db, const std::vector<std::string>& tables)
{
    SQLite::Statement q(db, "SELECT 1 FROM sqlite_schema WHERE type = 'table' AND name = ?");
    for (const auto& t : tables) {
        q.reset();
        q.bind(1, t);
        if (!q.executeStep()) {
            return false;
        }
    }
    return true;
}

Cell typed_cell(const SQLite::Column& column, const ColumnSpec& spec, const std::string& file)
{
    if (column.isNull()) {
        return Cell{Null{}};
    }
    const auto mismatch = [&] {
        return std::runtime_error(file + ": column " + spec.name + " is " + std::string(type_name(spec.type)) +
                                  " but the database holds '" + column.getString() + "'");
    };
    switch (spec.type) {
    case ColumnType::integer:
        if (!column.isInteger()) {
            throw mismatch();
        }
        return Cell{static_cast<std::int64_t>(column.getInt64())};
    case ColumnType::boolean:
        if (!column.isInteger() || (column.getInt64() != 0 && column.getInt64() != 1)) {
            throw mismatch();
        }
        return Cell{static_cast<std::int64_t>(column.getInt64())};
    case ColumnType::real:
        if (column.isInteger()) {
            return Cell{static_cast<double>(column.getInt64())};
        }
        if (!column.isFloat()) {
            throw mismatch();
        }
        return Cell{column.getDouble()};
    case ColumnType::text:
        if (!column.isText()) {
            throw mismatch();
        }
        return Cell{column.getString()};
    }
    throw mismatch();
}

std::size_t write_query_rows(SQLite::Statement& rows, const std::vector<ColumnSpec>& columns, const std::string& file,
                             CsvWriter& csv, ProgressCounter& counter)
{
    if (rows.getColumnCount() != static_cast<int>(columns.size())) {
        throw std::logic_error(file + ": the query returns " + std::to_string(rows.getColumnCount()) +
                               " columns, the codebook lists " + std::to_string(columns.size()));
    }
    std::vector<Cell> cells(columns.size());
    while (rows.executeStep()) {
        for (std::size_t i = 0; i < cells.size(); ++i) {
            cells[i] = typed_cell(rows.getColumn(static_cast<int>(i)), columns[i], file);
        }
        csv.write_row(cells);
        counter.row();
    }
    return counter.done();
}

void bind_study(SQLite::Statement& query, const ExportOptions& options)
{
    if (options.study) {
        query.bind(1, *options.study);
    } else {
        query.bind(1);
    }
}

std::string participant_match(SQLite::Database& db, const ExportOptions& options, const std::string& alias)
{
    std::string match = "(?1 IS NULL OR " + alias + ".study = ?1)";
    if (!options.include_preview) {
        SQLite::Statement column(db, "SELECT 1 FROM pragma_table_info('participants') WHERE name = 'preview_cell'");
        if (column.executeStep()) {
            match += " AND " + alias + ".preview_cell IS NULL";
        }
    }
    return match;
}

std::size_t count_of(SQLite::Statement& query)
{
    return query.executeStep() ? static_cast<std::size_t>(query.getColumn(0).getInt64()) : 0;
}

} // namespace clicker::exporting
