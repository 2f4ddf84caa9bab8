#pragma once
// The 2015 study's session folders (tests/fixtures/lambdas-2015/sessions).

#include <algorithm>
#include <filesystem>
#include <vector>

namespace clicker::testing {

inline std::filesystem::path lambdas_sessions_dir()
{
    return std::filesystem::path(CLICKER_FIXTURES_DIR) / "lambdas-2015" / "sessions";
}

// Every session folder, sorted by name.
inline std::vector<std::filesystem::path> lambdas_session_dirs()
{
    std::vector<std::filesystem::path> dirs;
    for (const auto& entry : std::filesystem::directory_iterator(lambdas_sessions_dir())) {
        if (entry.is_directory()) {
            dirs.push_back(entry.path());
        }
    }
    std::sort(dirs.begin(), dirs.end());
    return dirs;
}

} // namespace clicker::testing
