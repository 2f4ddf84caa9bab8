#include "server/storage/backup.hpp"

#include "server/storage/database.hpp"

#include <SQLiteCpp/Backup.h>
#include <SQLiteCpp/Database.h>
#include <SQLiteCpp/Statement.h>
#include <sqlite3.h>

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <stdexcept>
#include <thread>

namespace clicker::storage {

namespace {

void sync_path(const std::filesystem::path& path, int flags)
{
    const int fd = ::open(path.c_str(), flags | O_CLOEXEC);
    if (fd < 0) {
        throw std::runtime_error("cannot open " + path.string() + " to flush it: " + std::strerror(errno));
    }
    const int rc = ::fsync(fd);
    const int error = errno;
    ::close(fd);
    if (rc != 0) {
        throw std::runtime_error("cannot flush " + path.string() + " to disk: " + std::strerror(error));
    }
}

std::string first_problems(SQLite::Database& db)
{
    SQLite::Statement check(db, "PRAGMA integrity_check(5)");
    std::string out;
    while (check.executeStep()) {
        out += (out.empty() ? "" : "; ") + check.getColumn(0).getString();
    }
    return out;
}

// Removes the temporary copy unless the backup finished.
struct PartialFile {
    std::filesystem::path path;
    bool keep = false;
    ~PartialFile()
    {
        if (!keep) {
            std::error_code ec;
            std::filesystem::remove(path, ec);
            std::filesystem::remove(path.string() + "-journal", ec);
        }
    }
};

} // namespace

std::string integrity_check(const std::filesystem::path& file)
{
    const auto db = open_database(file, Access::read_only);
    return first_problems(*db);
}

BackupResult backup_database(const std::filesystem::path& source, const std::filesystem::path& destination)
{
    std::error_code ec;
    if (std::filesystem::exists(destination, ec)) {
        throw std::runtime_error(destination.string() + " already exists; a backup never overwrites a file");
    }
    const auto folder = destination.has_parent_path() ? destination.parent_path() : std::filesystem::path(".");
    std::filesystem::create_directories(folder, ec);
    if (ec) {
        throw std::runtime_error("cannot create the folder " + folder.string() + ": " + ec.message());
    }
    const auto src = open_database(source, Access::read_only);
    PartialFile partial{folder / ("." + destination.filename().string() + ".partial-" + std::to_string(::getpid()))};
    std::filesystem::remove(partial.path, ec);
    int version = 0;
    try {
        SQLite::Database copy(partial.path.string(), SQLite::OPEN_READWRITE | SQLite::OPEN_CREATE);
        {
            // All pages in one step: one read transaction, so the copy is one
            // commit's state. (Copying in slices would restart whenever the
            // server commits between two slices, and under load never end.)
            // In WAL mode the server's writer is not blocked meanwhile.
            SQLite::Backup backup(copy, *src);
            int rc = backup.executeStep(-1);
            for (int tries = 0; (rc == SQLITE_BUSY || rc == SQLITE_LOCKED) && tries < 100; ++tries) {
                std::this_thread::sleep_for(std::chrono::milliseconds(100));
                rc = backup.executeStep(-1);
            }
            if (rc != SQLITE_DONE) {
                throw std::runtime_error(std::string("the copy did not finish: ") + sqlite3_errstr(rc));
            }
        }
        // A rollback journal instead of WAL: the backup is one file to copy
        // around, and opening it read-only needs no -shm beside it.
        copy.exec("PRAGMA journal_mode = DELETE");
        const std::string check = first_problems(copy);
        if (check != "ok") {
            throw std::runtime_error("integrity_check of the copy failed: " + check);
        }
        version = copy.execAndGet("PRAGMA user_version").getInt();
    } catch (const SQLite::Exception& e) {
        throw std::runtime_error(std::string("cannot copy the database: ") + e.what());
    }
    sync_path(partial.path, O_RDONLY);
    // The name appears only once the copy is complete and on disk.
    if (::link(partial.path.c_str(), destination.c_str()) != 0) {
        throw std::runtime_error("cannot create " + destination.string() + ": " + std::strerror(errno));
    }
    sync_path(folder, O_RDONLY | O_DIRECTORY);
    BackupResult result;
    result.file = destination;
    result.schema_version = version;
    result.bytes = std::filesystem::file_size(destination, ec);
    return result;
}

} // namespace clicker::storage
