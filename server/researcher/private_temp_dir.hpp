#pragma once
// Where export files wait to be downloaded: payments.csv holds panel IDs, so
// they live in a directory only this process's user can enter (0700, made
// by mkdtemp under the system's temporary directory at the first export),
// each file created 0600 and never over an existing one. The directory and
// whatever is left in it go when the server stops. Thread-safe.

#include <filesystem>
#include <mutex>
#include <optional>
#include <string>

namespace clicker::researcher {

class PrivateTempDir {
public:
    explicit PrivateTempDir(std::string prefix) : prefix_(std::move(prefix)) {}
    ~PrivateTempDir();
    PrivateTempDir(const PrivateTempDir&) = delete;
    PrivateTempDir& operator=(const PrivateTempDir&) = delete;

    // A new empty file (0600) named `name` in the directory; throws
    // std::runtime_error when the directory or the file cannot be made.
    [[nodiscard]] std::filesystem::path create_file(const std::string& name);

private:
    std::string prefix_;
    std::mutex mutex_;
    std::optional<std::filesystem::path> dir_;
};

} // namespace clicker::researcher
