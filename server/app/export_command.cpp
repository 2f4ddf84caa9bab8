// clicker export: the study files (steps.csv ..., codebook.csv) and, under
// tables/, every table of the database as it is stored (less credentials
// and external IDs).
#include "server/app/commands.hpp"
#include "server/app/resource_paths.hpp"
#include "server/export/study_export.hpp"
#include "server/export/study_targets.hpp"
#include "server/export/table_export.hpp"
#include "server/phases/kinds.hpp"
#include "server/storage/file_owner.hpp"
#include "server/study/study.hpp"

#include <unistd.h>

#include <iostream>

namespace clicker::app {

namespace {

// Every study folder under `studies` that loads adds its environments' true
// tasks (the target of blocks that name none); a folder that does not load
// is reported and skipped (its blocks then get empty MAP metrics).
void add_study_targets(const std::filesystem::path& studies, exporting::ExportOptions& options)
{
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(studies, ec)) {
        if (!std::filesystem::is_regular_file(entry.path() / "study.json")) {
            continue;
        }
        const study::StudyLoad loaded = study::load_study(entry.path(), phases::standard_catalog());
        if (loaded.study) {
            exporting::add_target_tasks(*loaded.study, options);
        } else {
            std::cerr << "clicker export: skipping the study in " << entry.path().string() << " (not valid)\n";
        }
    }
    if (ec) {
        std::cerr << "clicker export: cannot read " << studies.string() << ": " << ec.message() << "\n";
    }
}

int run_export(const cli::ParsedArgs& args)
{
    const auto db = args.get("db");
    const auto out = args.get("out");
    if (!db || !out) {
        std::cerr << "clicker export: --db FILE and --out DIR are both required\n";
        return 2;
    }
    exporting::ExportOptions options;
    options.study = args.get("study");
    options.include_preview = args.has("include-preview");
    if (const auto studies = args.get("studies")) {
        add_study_targets(*studies, options);
    } else if (const auto root = find_resource_root(); root && std::filesystem::is_directory(*root / "studies")) {
        add_study_targets(*root / "studies", options);
    }
    // Progress on a terminal only (stderr), so piped output stays clean.
    const bool terminal = isatty(STDERR_FILENO) != 0;
    exporting::Progress progress;
    if (terminal) {
        progress = [](const std::string& file, std::size_t rows, std::size_t total) {
            const int percent = total == 0 ? 100 : static_cast<int>(100.0 * static_cast<double>(rows) /
                                                                    static_cast<double>(total));
            std::cerr << "\r\033[K  " << file << ": " << rows << " / " << total << " rows (" << percent << "%)"
                      << std::flush;
        };
    }
    try {
        for (const auto& file : exporting::export_study(*db, *out, options, progress)) {
            if (terminal) {
                std::cerr << "\r\033[K";
            }
            std::cout << file.path.string() << ": " << file.rows << " rows\n";
        }
        for (const auto& table :
             exporting::export_tables(*db, std::filesystem::path(*out) / "tables", options.include_preview)) {
            std::cout << table.file.string() << ": " << table.rows << " rows\n";
        }
    } catch (const std::exception& e) {
        storage::give_to_folder_owner(*db);
        std::cerr << "\nclicker export: " << e.what() << "\n";
        return 1;
    }
    storage::give_to_folder_owner(*db); // a root run may have made its -shm
    return 0;
}

} // namespace

Command export_command()
{
    return Command{
        cli::CommandSpec{"export",
                         "Write the study's analysis files (steps.csv, blocks.csv, participants.csv, responses.csv, "
                         "events.csv, payments.csv, codebook.csv; see docs/DATA.md) and the raw tables under "
                         "tables/, as RFC 4180 CSV (UTF-8, header row).",
                         {
                             {"db", "FILE", "the SQLite file to read (opened read-only)"},
                             {"out", "DIR", "the folder to write the CSV files into (created)"},
                             {"study", "NAME", "only this study's rows in the analysis files (default: all)"},
                             {"include-preview", "", "also the rows of researchers' preview participants (left out by default)"},
                             {"studies", "DIR",
                              "the folder of study folders, for the environments' true tasks (default: the "
                              "shipped studies/)"},
                         },
                         {},
                         {}},
        run_export};
}

} // namespace clicker::app
