#include "server/app/resource_paths.hpp"

#include <cstdlib>
#include <system_error>
#include <vector>

namespace clicker::app {

std::optional<std::filesystem::path> find_resource_root()
{
    std::vector<std::filesystem::path> candidates;
    if (const char* home = std::getenv("CLICKER_HOME"); home != nullptr && *home != '\0') {
        candidates.emplace_back(home);
    }
    std::error_code ec;
    const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        candidates.push_back(exe.parent_path().parent_path() / "share" / "clicker");
        candidates.push_back(exe.parent_path().parent_path().parent_path());
    }
    candidates.push_back(std::filesystem::current_path(ec));
    for (const auto& root : candidates) {
        if (std::filesystem::is_regular_file(root / "web" / "index.html", ec)) {
            return std::filesystem::weakly_canonical(root, ec);
        }
    }
    return std::nullopt;
}

} // namespace clicker::app
