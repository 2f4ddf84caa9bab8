#include "server/export/study_export.hpp"

#include "server/export/csv.hpp"
#include "server/storage/database.hpp"

#include <SQLiteCpp/Database.h>
#include <SQLiteCpp/Transaction.h>

#include <fstream>
#include <stdexcept>

namespace clicker::exporting {

std::vector<std::string> export_header(SQLite::Database& db, const ExportFile& file, const ExportOptions& options)
{
    std::vector<std::string> header;
    for (const auto& c : file.columns(db, options)) {
        header.push_back(c.name);
    }
    return header;
}

std::size_t write_export_file(SQLite::Database& db, const ExportFile& file, const ExportOptions& options,
                              std::ostream& out, const Progress& progress)
{
    // Reading through a memory map saves a pread per page of a large scan
    // (a connection setting; harmless for the caller's later queries).
    db.exec("PRAGMA mmap_size = 1073741824");
    const std::vector<ColumnSpec> columns = file.columns(db, options);
    CsvWriter csv(out);
    std::vector<std::string> header;
    header.reserve(columns.size());
    for (const auto& c : columns) {
        header.push_back(c.name);
    }
    csv.write_header(header);
    return file.rows(db, options, columns, csv, progress);
}

std::size_t write_export_file(SQLite::Database& db, const ExportFile& file, const std::optional<std::string>& study,
                              std::ostream& out, const Progress& progress)
{
    ExportOptions options;
    options.study = study;
    return write_export_file(db, file, options, out, progress);
}

std::vector<WrittenFile> export_study(const std::filesystem::path& db_file, const std::filesystem::path& out_dir,
                                      const ExportOptions& options, const Progress& progress)
{
    auto db = storage::open_database(db_file, storage::Access::read_only);
    std::filesystem::create_directories(out_dir);
    // One read transaction: every file comes from the same snapshot.
    SQLite::Transaction snapshot(*db, SQLite::TransactionBehavior::DEFERRED);
    std::vector<WrittenFile> written;
    // A large stream buffer: the export writes millions of short records.
    std::vector<char> buffer(1 << 20);
    for (const ExportFile& f : export_files()) {
        WrittenFile result{f.name, out_dir / f.name, 0};
        std::ofstream out;
        out.rdbuf()->pubsetbuf(buffer.data(), static_cast<std::streamsize>(buffer.size()));
        out.open(result.path, std::ios::binary | std::ios::trunc);
        if (!out) {
            throw std::runtime_error("cannot write " + result.path.string());
        }
        result.rows = write_export_file(*db, f, options, out, progress);
        out.flush();
        if (!out) {
            throw std::runtime_error("writing " + result.path.string() + " failed");
        }
        written.push_back(std::move(result));
    }
    return written;
}

std::vector<WrittenFile> export_study(const std::filesystem::path& db_file, const std::filesystem::path& out_dir,
                                      const std::optional<std::string>& study, const Progress& progress)
{
    ExportOptions options;
    options.study = study;
    return export_study(db_file, out_dir, options, progress);
}

} // namespace clicker::exporting
