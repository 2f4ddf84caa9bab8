#include "server/storage/database_lock.hpp"

#include <fcntl.h>
#include <pwd.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>

namespace clicker::storage {

namespace {

std::string user_name(uid_t uid)
{
    if (const passwd* pw = ::getpwuid(uid)) {
        return pw->pw_name;
    }
    return "uid " + std::to_string(uid);
}

std::string owner_of(const std::filesystem::path& path)
{
    struct stat st {};
    return ::stat(path.c_str(), &st) == 0 ? user_name(st.st_uid) : std::string("?");
}

std::string read_holder(int fd)
{
    char text[256] = {};
    const ssize_t n = ::pread(fd, text, sizeof text - 1, 0);
    std::string holder = n > 0 ? std::string(text, static_cast<std::size_t>(n)) : std::string();
    while (!holder.empty() && (holder.back() == '\n' || holder.back() == '\0')) {
        holder.pop_back();
    }
    return holder.empty() ? std::string("another process") : holder;
}

std::filesystem::path folder_of(const std::filesystem::path& db_file)
{
    return db_file.has_parent_path() ? db_file.parent_path() : std::filesystem::path(".");
}

} // namespace

std::filesystem::path DatabaseLock::lock_file(const std::filesystem::path& db_file)
{
    return std::filesystem::path(db_file.string() + ".lock");
}

DatabaseLock::DatabaseLock(DatabaseLock&& other) noexcept : fd_(std::exchange(other.fd_, -1)) {}

DatabaseLock::~DatabaseLock()
{
    if (fd_ >= 0) {
        ::close(fd_); // releases the flock
    }
}

std::optional<DatabaseLock> DatabaseLock::acquire(const std::filesystem::path& db_file, const std::string& holder,
                                                  std::string& problem)
{
    const auto file = lock_file(db_file);
    std::error_code ec;
    std::filesystem::create_directories(folder_of(db_file), ec);
    const int fd = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0640);
    if (fd < 0) {
        problem = "cannot create the lock file " + file.string() + ": " + std::strerror(errno);
        return std::nullopt;
    }
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
        const int error = errno;
        problem = error == EWOULDBLOCK ? "another clicker already serves " + db_file.string() + " (" + read_holder(fd) +
                                             "); stop it first, or give this server its own --db"
                                       : "cannot lock " + file.string() + ": " + std::strerror(error);
        ::close(fd);
        return std::nullopt;
    }
    DatabaseLock lock(fd);
    if (!lock.rewrite_holder(holder)) {
        problem = "cannot write the lock file " + file.string() + ": " + std::strerror(errno);
        return std::nullopt; // closing the descriptor releases the lock
    }
    return lock;
}

bool DatabaseLock::rewrite_holder(const std::string& holder)
{
    const std::string text = holder + "\n";
    return ::ftruncate(fd_, 0) == 0 && ::pwrite(fd_, text.data(), text.size(), 0) == static_cast<ssize_t>(text.size());
}

bool DatabaseLock::held_by_another(const std::filesystem::path& db_file, std::string& holder)
{
    const int fd = ::open(lock_file(db_file).c_str(), O_RDONLY | O_CLOEXEC | O_NOFOLLOW);
    if (fd < 0) {
        return false; // never served
    }
    const bool held = ::flock(fd, LOCK_SH | LOCK_NB) != 0 && errno == EWOULDBLOCK;
    if (held) {
        holder = read_holder(fd);
    }
    ::close(fd);
    return held;
}

std::string write_access_problem(const std::filesystem::path& db_file)
{
    const std::string me = user_name(::geteuid());
    std::error_code ec;
    // The folder, or the nearest one above it that exists (it will be created).
    auto folder = folder_of(db_file);
    while (!std::filesystem::exists(folder, ec)) {
        const auto up = folder.parent_path();
        if (up.empty() || up == folder) {
            folder = up.empty() ? std::filesystem::path(".") : up;
            break;
        }
        folder = up;
    }
    // SQLite creates the -wal and -shm files beside the database: the folder
    // must be writable, not only the file.
    if (::faccessat(AT_FDCWD, folder.c_str(), W_OK | X_OK, AT_EACCESS) != 0) {
        return "the folder " + folder.string() + " is not writable by this process (user " + me +
               "; the folder belongs to " + owner_of(folder) + "): " + std::strerror(errno);
    }
    for (const char* suffix : {"", "-wal", "-shm"}) {
        const std::filesystem::path file = db_file.string() + suffix;
        if (std::filesystem::exists(file, ec) && ::faccessat(AT_FDCWD, file.c_str(), R_OK | W_OK, AT_EACCESS) != 0) {
            return "the database file " + file.string() + " is not writable by this process (user " + me +
                   "; the file belongs to " + owner_of(file) + "): " + std::strerror(errno);
        }
    }
    return {};
}

} // namespace clicker::storage
