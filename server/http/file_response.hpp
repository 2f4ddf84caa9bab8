#pragma once
// Answering GET/HEAD with a file from disk (the web root's pages, the study
// folder's images), with the security headers and revalidation.

#include "server/http/request.hpp"

#include <boost/beast/http.hpp>

#include <filesystem>
#include <string_view>

namespace clicker::web {

// `file` is canonical and already checked to be servable; a file that
// vanished in between answers 404. `csp` is the Content-Security-Policy.
[[nodiscard]] boost::beast::http::message_generator file_response(const Request& req, const std::filesystem::path& file,
                                                                  std::string_view csp);

} // namespace clicker::web
