#include "server/export/study_export.hpp"

#include "server/export/csv.hpp"
#include "server/storage/database.hpp"

#include <SQLiteCpp/Database.h>
#include <SQLiteCpp/Statement.h>
#include <SQLiteCpp/Transaction.h>

#include <fstream>
#include <stdexcept>

namespace clicker::exporting {

namespace {

constexpr std::size_t progress_every = 10000;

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
    case ColumnType::boolean: {
        if (!column.isInteger() || (column.getInt64() != 0 && column.getInt64() != 1)) {
            throw mismatch();
        }
        return Cell{static_cast<std::int64_t>(column.getInt64())};
    }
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

} // namespace

std::size_t write_export_file(SQLite::Database& db, const ExportFile& file, const std::optional<std::string>& study,
                              std::ostream& out, const Progress& progress)
{
    if (&file == &codebook_file()) {
        return write_codebook(out);
    }
    CsvWriter csv(out);
    std::vector<std::string> header;
    for (const auto& c : file.columns) {
        header.push_back(c.name);
    }
    csv.write_header(header);
    if (!has_tables(db, file.tables)) {
        return 0;
    }
    SQLite::Statement rows(db, file.sql);
    if (rows.getColumnCount() != static_cast<int>(file.columns.size())) {
        throw std::logic_error(file.name + ": the query returns " + std::to_string(rows.getColumnCount()) +
                               " columns, the codebook lists " + std::to_string(file.columns.size()));
    }
    if (study) {
        rows.bind(1, *study);
    } else {
        rows.bind(1);
    }
    std::vector<Cell> cells(file.columns.size());
    std::size_t count = 0;
    while (rows.executeStep()) {
        for (std::size_t i = 0; i < cells.size(); ++i) {
            cells[i] = typed_cell(rows.getColumn(static_cast<int>(i)), file.columns[i], file.name);
        }
        csv.write_row(cells);
        if (++count % progress_every == 0 && progress) {
            progress(file.name, count);
        }
    }
    if (progress) {
        progress(file.name, count);
    }
    return count;
}

std::size_t write_codebook(std::ostream& out)
{
    const ExportFile& self = codebook_file();
    CsvWriter csv(out);
    std::vector<std::string> header;
    for (const auto& c : self.columns) {
        header.push_back(c.name);
    }
    csv.write_header(header);
    std::size_t count = 0;
    const auto write_file = [&](const ExportFile& f) {
        for (const auto& c : f.columns) {
            csv.write_row({Cell{f.name}, Cell{c.name}, Cell{std::string(type_name(c.type))}, Cell{c.unit},
                           Cell{c.allowed}, Cell{c.meaning}});
            ++count;
        }
    };
    for (const auto& f : export_files()) {
        write_file(f);
    }
    write_file(self);
    return count;
}

std::vector<WrittenFile> export_study(const std::filesystem::path& db_file, const std::filesystem::path& out_dir,
                                      const std::optional<std::string>& study, const Progress& progress)
{
    auto db = storage::open_database(db_file, storage::Access::read_only);
    std::filesystem::create_directories(out_dir);
    // One read transaction: every file comes from the same snapshot.
    SQLite::Transaction snapshot(*db, SQLite::TransactionBehavior::DEFERRED);
    std::vector<WrittenFile> written;
    std::vector<const ExportFile*> files;
    for (const auto& f : export_files()) {
        files.push_back(&f);
    }
    files.push_back(&codebook_file());
    for (const ExportFile* f : files) {
        WrittenFile result{f->name, out_dir / f->name, 0};
        std::ofstream out(result.path, std::ios::binary | std::ios::trunc);
        if (!out) {
            throw std::runtime_error("cannot write " + result.path.string());
        }
        result.rows = write_export_file(*db, *f, study, out, progress);
        out.flush();
        if (!out) {
            throw std::runtime_error("writing " + result.path.string() + " failed");
        }
        written.push_back(std::move(result));
    }
    return written;
}

} // namespace clicker::exporting
