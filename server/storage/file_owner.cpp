#include "server/storage/file_owner.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <string>
#include <vector>

namespace clicker::storage {

namespace {

// lstat and lchown: a link planted in the folder cannot redirect the change.
bool give(const std::string& path, const struct stat& owner, bool directory)
{
    struct stat st {};
    if (::lstat(path.c_str(), &st) != 0 || st.st_uid != 0) {
        return false;
    }
    if (directory ? !S_ISDIR(st.st_mode) : !S_ISREG(st.st_mode)) {
        return false;
    }
    return ::lchown(path.c_str(), owner.st_uid, owner.st_gid) == 0;
}

} // namespace

int give_to_folder_owner(const std::filesystem::path& db_file)
{
    if (::geteuid() != 0) {
        return 0;
    }
    std::error_code ec;
    const auto absolute = std::filesystem::absolute(db_file, ec).lexically_normal();
    if (ec) {
        return 0;
    }
    std::vector<std::filesystem::path> root_folders; // from the database's folder upwards
    struct stat owner {};
    for (auto folder = absolute.parent_path();; folder = folder.parent_path()) {
        if (::lstat(folder.c_str(), &owner) != 0 || !S_ISDIR(owner.st_mode)) {
            return 0;
        }
        if (owner.st_uid != 0) {
            break;
        }
        if (folder == folder.root_path() || folder.empty()) {
            return 0; // root's all the way up: leave it
        }
        root_folders.push_back(folder);
    }
    int changed = 0;
    for (const auto& folder : root_folders) {
        changed += give(folder.string(), owner, true) ? 1 : 0;
    }
    for (const char* suffix : {"", "-wal", "-shm", "-journal", ".lock"}) {
        changed += give(absolute.string() + suffix, owner, false) ? 1 : 0;
    }
    return changed;
}

} // namespace clicker::storage
