#pragma once
// The files of a study export and their codebook. Each file names its
// columns (documented: type, unit, allowed values, meaning) and a writer
// that produces exactly those columns, so the CSV, the codebook and the type
// checks can never disagree. Columns may depend on the data (participants.csv
// has one column per survey item): `columns(db, options)` gives them for a
// database, and both the header and codebook.csv use that one list.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace SQLite {
class Database;
}

namespace clicker::exporting {

class CsvWriter;

enum class ColumnType { integer, real, text, boolean };
[[nodiscard]] std::string_view type_name(ColumnType type);

struct ColumnSpec {
    std::string name;
    ColumnType type = ColumnType::text;
    std::string unit;    // "" when unitless
    std::string allowed; // allowed values or range, in words
    std::string meaning;
};

struct ExportOptions {
    // Only this study's rows (participants.study); every study when empty.
    std::optional<std::string> study;
    // The target task of blocks whose block JSON names none (the environment's
    // true task lives in the study folder, not in the database), keyed by
    // (study, environment). Without it such blocks get empty MAP metrics.
    std::map<std::pair<std::string, std::string>, std::string> target_tasks;
    // Need-for-speed Figure 6: a step is "fast" when its interval is below this.
    double fast_below_ms = 1250.0;
    // Researchers' preview participants (migration 0013) are left out unless asked for.
    bool include_preview = false;
};

// Progress of one file: rows written so far and the rows it will have.
// Called every few thousand rows and once at the end of each file.
using Progress = std::function<void(const std::string& file, std::size_t rows_done, std::size_t rows_total)>;

// Counts rows for a Progress callback.
class ProgressCounter {
public:
    ProgressCounter(const Progress& progress, std::string file, std::size_t total)
        : progress_(progress), file_(std::move(file)), total_(total)
    {
    }
    void row()
    {
        if (++done_ % every_ == 0 && progress_) {
            progress_(file_, done_, total_);
        }
    }
    std::size_t finish()
    {
        if (progress_) {
            progress_(file_, done_, done_ > total_ ? done_ : total_);
        }
        return done_;
    }
    [[nodiscard]] std::size_t done() const { return done_; }

private:
    static constexpr std::size_t every_ = 5000;
    const Progress& progress_;
    std::string file_;
    std::size_t total_ = 0;
    std::size_t done_ = 0;
};

struct ExportFile {
    std::string name;        // e.g. "steps.csv"
    std::string description; // one line, for the codebook and docs/DATA.md
    // The columns for this database (static files ignore the arguments).
    std::function<std::vector<ColumnSpec>(SQLite::Database&, const ExportOptions&)> columns;
    // Writes the rows (the header is already written) and returns their count.
    std::function<std::size_t(SQLite::Database&, const ExportOptions&, const std::vector<ColumnSpec>&, CsvWriter&,
                              const Progress&)>
        rows;
};

// Every file of a study export, codebook.csv last.
[[nodiscard]] const std::vector<ExportFile>& export_files();
// The file named `name` (codebook.csv included), or nullptr.
[[nodiscard]] const ExportFile* find_export_file(std::string_view name);
// codebook.csv.
[[nodiscard]] const ExportFile& codebook_file();

} // namespace clicker::exporting
