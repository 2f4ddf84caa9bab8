#pragma once
// One server per database. Two `clicker serve` processes on one file would
// each trust their own memory of the participants (cells filled, phases
// reached) and assign and store over each other, so the second refuses to
// start. The lock is an flock on "<db>.lock" beside the file: the kernel
// drops it when the holder exits, even on kill -9, so it never goes stale.

#include <filesystem>
#include <optional>
#include <string>

namespace clicker::storage {

class DatabaseLock {
public:
    DatabaseLock(DatabaseLock&& other) noexcept;
    DatabaseLock& operator=(DatabaseLock&&) = delete;
    DatabaseLock(const DatabaseLock&) = delete;
    DatabaseLock& operator=(const DatabaseLock&) = delete;
    ~DatabaseLock();

    // Takes the lock for `db_file` and writes `holder` (e.g. "pid 12 serving
    // on 127.0.0.1:8080") into the lock file. When another process holds it,
    // or the lock file cannot be made, returns nullopt and sets `problem` to
    // one line saying so (naming the holder).
    [[nodiscard]] static std::optional<DatabaseLock> acquire(const std::filesystem::path& db_file,
                                                             const std::string& holder, std::string& problem);

    // Replaces the holder line (e.g. with the address actually bound, once
    // the server listens: clicker admin finds the server there). False when
    // the file cannot be written; the lock holds either way.
    bool rewrite_holder(const std::string& holder);

    // Whether a process holds the lock of `db_file` now (and who, in `holder`).
    [[nodiscard]] static bool held_by_another(const std::filesystem::path& db_file, std::string& holder);

    [[nodiscard]] static std::filesystem::path lock_file(const std::filesystem::path& db_file);

private:
    explicit DatabaseLock(int fd) : fd_(fd) {}
    int fd_ = -1;
};

// Whether this process can create or write the database: its folder, and
// the file with its -wal and -shm when they exist. Empty when it can; else
// one line naming the path, its owner and this process's user.
[[nodiscard]] std::string write_access_problem(const std::filesystem::path& db_file);

} // namespace clicker::storage
