// clicker export: the study files (steps.csv ..., codebook.csv) and, under
// tables/, every table of the database as it is stored.
#include "server/app/commands.hpp"
#include "server/export/study_export.hpp"
#include "server/export/table_export.hpp"

#include <unistd.h>

#include <iostream>

namespace clicker::app {

namespace {

int run_export(const cli::ParsedArgs& args)
{
    const auto db = args.get("db");
    const auto out = args.get("out");
    if (!db || !out) {
        std::cerr << "clicker export: --db FILE and --out DIR are both required\n";
        return 2;
    }
    const std::optional<std::string> study = args.get("study");
    // Progress on a terminal only (stderr), so piped output stays clean.
    const bool terminal = isatty(STDERR_FILENO) != 0;
    exporting::Progress progress;
    if (terminal) {
        progress = [](const std::string& file, std::size_t rows) {
            std::cerr << "\r  " << file << ": " << rows << " rows" << std::flush;
        };
    }
    try {
        for (const auto& file : exporting::export_study(*db, *out, study, progress)) {
            if (terminal) {
                std::cerr << "\r\033[K";
            }
            std::cout << file.path.string() << ": " << file.rows << " rows\n";
        }
        for (const auto& table : exporting::export_tables(*db, std::filesystem::path(*out) / "tables")) {
            std::cout << table.file.string() << ": " << table.rows << " rows\n";
        }
    } catch (const std::exception& e) {
        std::cerr << "\nclicker export: " << e.what() << "\n";
        return 1;
    }
    return 0;
}

} // namespace

Command export_command()
{
    return Command{cli::CommandSpec{"export",
                                    "Write the study's analysis files (steps.csv, ..., codebook.csv; see docs/DATA.md) "
                                    "and every raw table under tables/, as RFC 4180 CSV (UTF-8, header row).",
                                    {
                                        {"db", "FILE", "the SQLite file to read (opened read-only)"},
                                        {"out", "DIR", "the folder to write the CSV files into (created)"},
                                        {"study", "NAME", "only this study's rows in the analysis files (default: all)"},
                                    },
                                    {},
                                    {}},
                   run_export};
}

} // namespace clicker::app
