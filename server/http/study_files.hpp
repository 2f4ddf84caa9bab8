#pragma once
// Images from the study folder, for rich text (`![alt](images/room.png)`):
// GET /study/<path relative to the study folder>. Only image types, only
// files under the canonical study folder (the same decoding and
// canonicalisation as the web root: "..", encoded dots, backslashes, NUL and
// symlinks out of the folder are refused), so study.json and the texts are
// never served. SVG is left out: it can carry script.

#include "server/http/route_table.hpp"
#include "server/http/static_files.hpp"

#include <filesystem>
#include <string_view>

namespace clicker::web {

inline constexpr std::string_view study_files_prefix = "/study/";

// True for the extensions served from the study folder (.png .jpg .jpeg .gif .webp).
[[nodiscard]] bool is_study_image(const std::filesystem::path& file);

// The image a request target names (the target starts with study_files_prefix);
// not_found for anything that is not an image under the folder.
[[nodiscard]] ResolvedFile resolve_study_image(const std::filesystem::path& canonical_study_folder,
                                               std::string_view target);

// Registers GET and HEAD /study/ for the images of `study_folder`.
void add_study_file_routes(RouteTable& table, const std::filesystem::path& study_folder);

} // namespace clicker::web
