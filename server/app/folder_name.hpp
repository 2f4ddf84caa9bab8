#pragma once

#include <filesystem>
#include <string>

namespace clicker::app {

// A folder's own name, also for "dir/", "dir/." and ".".
std::string folder_name(const std::filesystem::path& dir);

} // namespace clicker::app
