// clicker backup: a consistent copy of the database while `clicker serve`
// runs, checked (integrity_check, schema version) and described, so the
// operator sees what the copy holds. docs/OPERATIONS.md restores one.
#include "server/app/commands.hpp"
#include "server/storage/backup.hpp"
#include "server/storage/database_contents.hpp"
#include "server/storage/file_owner.hpp"
#include "server/storage/migrations.hpp"

#include <algorithm>
#include <charconv>
#include <ctime>
#include <iostream>
#include <vector>

namespace clicker::app {

namespace {

// <stem>-YYYYMMDDTHHMMSSZ.sqlite: sorts by time, one per second.
std::filesystem::path timestamped(const std::filesystem::path& folder, const std::filesystem::path& db)
{
    const std::time_t now = std::time(nullptr);
    std::tm tm{};
    gmtime_r(&now, &tm);
    char stamp[32];
    std::strftime(stamp, sizeof stamp, "%Y%m%dT%H%M%SZ", &tm);
    return folder / (db.stem().string() + "-" + stamp + ".sqlite");
}

// The backups of `db` in `folder` (named as `timestamped` names them), oldest first.
std::vector<std::filesystem::path> earlier_backups(const std::filesystem::path& folder, const std::filesystem::path& db)
{
    const std::string prefix = db.stem().string() + "-";
    std::vector<std::filesystem::path> found;
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(folder, ec)) {
        const std::string name = entry.path().filename().string();
        // prefix + 16-character stamp + ".sqlite"
        if (entry.is_regular_file() && name.size() == prefix.size() + 16 + 7 && name.rfind(prefix, 0) == 0 &&
            name.substr(name.size() - 7) == ".sqlite" && name[prefix.size() + 8] == 'T') {
            found.push_back(entry.path());
        }
    }
    std::sort(found.begin(), found.end());
    return found;
}

std::string megabytes(std::uintmax_t bytes)
{
    char text[32];
    std::snprintf(text, sizeof text, "%.1f MB", static_cast<double>(bytes) / 1e6);
    return text;
}

int run_backup(const cli::ParsedArgs& args)
{
    const auto db = args.get("db");
    const auto out = args.get("out");
    if (!db || !out) {
        std::cerr << "clicker backup: --db FILE and --out FILE (or --out FOLDER/) are both required\n";
        return 2;
    }
    std::error_code ec;
    const bool into_folder = out->back() == '/' || std::filesystem::is_directory(*out, ec);
    int keep = 0;
    if (const auto k = args.get("keep")) {
        const auto [end, parse_ec] = std::from_chars(k->data(), k->data() + k->size(), keep);
        if (parse_ec != std::errc{} || end != k->data() + k->size() || keep < 1 || keep > 100000) {
            std::cerr << "clicker backup: --keep must be a whole number from 1 to 100000\n";
            return 2;
        }
        if (!into_folder) {
            std::cerr << "clicker backup: --keep needs --out FOLDER/ (it removes the oldest backups there)\n";
            return 2;
        }
    }
    const std::filesystem::path destination = into_folder ? timestamped(*out, *db) : std::filesystem::path(*out);
    storage::BackupResult result;
    storage::DatabaseContents contents;
    try {
        result = storage::backup_database(*db, destination);
        contents = storage::read_contents(result.file);
    } catch (const std::exception& e) {
        storage::give_to_folder_owner(*db); // a root run may have made the -shm
        std::cerr << "clicker backup: " << e.what() << "\n";
        return 1;
    }
    storage::give_to_folder_owner(*db);
    const int known = static_cast<int>(storage::embedded_migrations().size());
    std::cout << "backup of " << *db << " written to " << result.file.string() << " (" << megabytes(result.bytes)
              << ")\n"
              << "  integrity_check: ok; schema version " << result.schema_version
              << (result.schema_version == known ? " (this clicker's)"
                                                 : " (this clicker writes " + std::to_string(known) + ")")
              << "\n"
              << storage::describe(contents);
    if (keep > 0) {
        const auto all = earlier_backups(destination.parent_path(), *db);
        for (std::size_t i = 0; i + static_cast<std::size_t>(keep) < all.size(); ++i) {
            if (std::filesystem::remove(all[i], ec)) {
                std::cout << "removed the older backup " << all[i].string() << "\n";
            } else {
                std::cerr << "clicker backup: cannot remove " << all[i].string() << ": " << ec.message() << "\n";
            }
        }
    }
    return 0;
}

} // namespace

Command backup_command()
{
    return Command{
        cli::CommandSpec{"backup",
                         "Copy the database while `clicker serve` runs (SQLite's online backup: one consistent "
                         "snapshot), check the copy (integrity_check, schema version) and print what it holds.",
                         {
                             {"db", "FILE", "the SQLite file to copy (opened read-only)"},
                             {"out", "FILE|FOLDER/",
                              "the copy to create (never overwritten); a folder: <name>-<UTC time>.sqlite in it"},
                             {"keep", "N", "with a folder: keep only the newest N backups of this database there"},
                         },
                         {},
                         {}},
        run_backup};
}

} // namespace clicker::app
