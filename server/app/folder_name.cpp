#include "server/app/folder_name.hpp"

namespace clicker::app {

std::string folder_name(const std::filesystem::path& dir)
{
    std::filesystem::path p = dir.lexically_normal();
    while (!p.empty() && p.filename().empty()) {
        p = p.parent_path();
    }
    if (p.filename() == "." || p.filename() == "..") {
        p = std::filesystem::absolute(p).lexically_normal();
    }
    return p.filename().string();
}

} // namespace clicker::app
