#pragma once
// Where the shipped web/ and studies/ folders are: beside the source tree for
// a build (build/bin/clicker), or under share/clicker for an install.

#include <filesystem>
#include <optional>

namespace clicker::app {

// The first of: $CLICKER_HOME, <exe>/../share/clicker, <exe>/../.. (the
// source tree of build/bin/clicker), the current folder, that holds
// web/index.html. nullopt when none does.
[[nodiscard]] std::optional<std::filesystem::path> find_resource_root();

} // namespace clicker::app
