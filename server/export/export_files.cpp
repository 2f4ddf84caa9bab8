#include "server/export/csv.hpp"
#include "server/export/files.hpp"

namespace clicker::exporting {

std::string_view type_name(ColumnType type)
{
    switch (type) {
    case ColumnType::integer: return "integer";
    case ColumnType::real: return "real";
    case ColumnType::text: return "text";
    case ColumnType::boolean: return "boolean";
    }
    return "text";
}

namespace {

std::vector<ColumnSpec> codebook_columns()
{
    using Type = ColumnType;
    return {
        {"file", Type::text, "", "a file name of this export", "The CSV file the column is in."},
        {"column", Type::text, "", "", "The column's header."},
        {"type", Type::text, "", "integer, real, text, boolean",
         "integer/real: plain decimal numbers; boolean: 0 or 1; text: UTF-8, where a value beginning with "
         "= + - @ tab CR LF or an apostrophe carries one extra leading apostrophe (remove it when reading)."},
        {"unit", Type::text, "", "", "The unit of a number; empty when it has none."},
        {"allowed", Type::text, "", "", "The values or range the column takes; an empty cell means missing."},
        {"meaning", Type::text, "", "", "What the column records."},
    };
}

std::size_t write_codebook_rows(SQLite::Database& db, const ExportOptions& options, const std::vector<ColumnSpec>&,
                                CsvWriter& csv, const Progress& progress)
{
    std::vector<std::pair<std::string, std::vector<ColumnSpec>>> files;
    std::size_t total = 0;
    for (const ExportFile& f : export_files()) {
        files.emplace_back(f.name, f.columns(db, options));
        total += files.back().second.size();
    }
    ProgressCounter counter(progress, "codebook.csv", total);
    for (const auto& [name, columns] : files) {
        for (const ColumnSpec& c : columns) {
            csv.write_row({Cell{name}, Cell{c.name}, Cell{std::string(type_name(c.type))}, Cell{c.unit},
                           Cell{c.allowed}, Cell{c.meaning}});
            counter.row();
        }
    }
    return counter.finish();
}

} // namespace

ExportFile codebook_definition()
{
    return ExportFile{"codebook.csv", "Every column of every exported file: its meaning, unit, type and allowed values.",
                      [](SQLite::Database&, const ExportOptions&) { return codebook_columns(); }, write_codebook_rows};
}

const std::vector<ExportFile>& export_files()
{
    static const std::vector<ExportFile> files{steps_file(),     blocks_file(), participants_file(), responses_file(),
                                               events_file(),    payments_file(), codebook_definition()};
    return files;
}

const ExportFile& codebook_file() { return export_files().back(); }

const ExportFile* find_export_file(std::string_view name)
{
    for (const auto& f : export_files()) {
        if (f.name == name) {
            return &f;
        }
    }
    return nullptr;
}

} // namespace clicker::exporting
