#include "server/researcher/private_temp_dir.hpp"

#include <fcntl.h>
#include <stdlib.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <system_error>
#include <vector>

namespace clicker::researcher {

PrivateTempDir::~PrivateTempDir()
{
    if (dir_) {
        std::error_code ec;
        std::filesystem::remove_all(*dir_, ec);
    }
}

std::filesystem::path PrivateTempDir::create_file(const std::string& name)
{
    std::filesystem::path dir;
    {
        std::lock_guard lock(mutex_);
        if (!dir_) {
            const std::string pattern = (std::filesystem::temp_directory_path() / (prefix_ + "-XXXXXX")).string();
            std::vector<char> buffer(pattern.begin(), pattern.end());
            buffer.push_back('\0');
            // mkdtemp creates the directory 0700 with a name nobody can predict.
            if (::mkdtemp(buffer.data()) == nullptr) {
                throw std::runtime_error("cannot create a private temporary directory: " + std::string(std::strerror(errno)));
            }
            dir_ = std::filesystem::path(buffer.data());
        }
        dir = *dir_;
    }
    const auto path = dir / name;
    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
    if (fd < 0) {
        throw std::runtime_error("cannot create " + path.string() + ": " + std::strerror(errno));
    }
    ::close(fd);
    return path;
}

} // namespace clicker::researcher
