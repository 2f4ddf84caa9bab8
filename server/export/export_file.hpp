#pragma once
// The files of a study export and their codebook: each file is a list of
// documented columns and the one SELECT that produces them, so the CSV, the
// codebook and the type checks can never disagree.

#include <string>
#include <string_view>
#include <vector>

namespace clicker::exporting {

enum class ColumnType { integer, real, text, boolean };
[[nodiscard]] std::string_view type_name(ColumnType type);

struct ColumnSpec {
    std::string name;
    ColumnType type = ColumnType::text;
    std::string unit;    // "" when unitless
    std::string allowed; // allowed values or range, in words
    std::string meaning;
};

struct ExportFile {
    std::string name;        // e.g. "steps.csv"
    std::string description; // one line, for the codebook and docs/DATA.md
    std::vector<ColumnSpec> columns;
    // A SELECT whose result columns are `columns`, in order; ?1 is the study
    // name or NULL for every study.
    std::string sql;
    // Tables the SELECT needs: the file is skipped on a database without them.
    std::vector<std::string> tables;
};

// Every file of a study export except codebook.csv, in the codebook's order.
[[nodiscard]] const std::vector<ExportFile>& export_files();
// The file named `name` (codebook.csv included), or nullptr.
[[nodiscard]] const ExportFile* find_export_file(std::string_view name);
// The codebook's own description.
[[nodiscard]] const ExportFile& codebook_file();

} // namespace clicker::exporting
