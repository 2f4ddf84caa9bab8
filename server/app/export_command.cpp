// clicker export: write every table of a study database as CSV.
#include "server/app/commands.hpp"
#include "server/export/table_export.hpp"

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
    try {
        for (const auto& table : exporting::export_tables(*db, *out)) {
            std::cout << table.file.string() << ": " << table.rows << " rows\n";
        }
    } catch (const std::exception& e) {
        std::cerr << "clicker export: " << e.what() << "\n";
        return 1;
    }
    return 0;
}

} // namespace

Command export_command()
{
    return Command{cli::CommandSpec{"export",
                                    "Write one RFC 4180 CSV file (UTF-8, header row) per table of a Clicker database.",
                                    {
                                        {"db", "FILE", "the SQLite file to read (opened read-only)"},
                                        {"out", "DIR", "the folder to write <table>.csv files into (created)"},
                                    },
                                    {},
                                    {}},
                   run_export};
}

} // namespace clicker::app
