#pragma once
// Files of the researcher area (web/researcher/) and the plotting library
// (web/node_modules/uplot/dist/, under /vendor/). Paths are resolved like any
// static file (decoded, canonicalised, kept under their folder).

#include "server/http/request.hpp"

#include <boost/beast/http.hpp>

#include <filesystem>
#include <optional>
#include <string_view>

namespace clicker::researcher {

// The pages anyone may load: the sign-in page and what it needs.
[[nodiscard]] bool is_public_researcher_file(std::string_view relative_path);

// The file for `target` under `folder` (a canonical folder), or nullopt when
// it does not exist or would leave the folder.
[[nodiscard]] std::optional<std::filesystem::path> file_under(const std::filesystem::path& folder,
                                                              std::string_view relative_target);

// A file answer with the security headers; never cached (the pages belong to
// a signed-in area).
[[nodiscard]] boost::beast::http::message_generator file_response(const web::Request& request,
                                                                  const std::filesystem::path& file,
                                                                  boost::beast::http::status status);

} // namespace clicker::researcher
