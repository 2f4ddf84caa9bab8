#pragma once
// Mapping a request target to a file under the web root, safely: decode
// first, then canonicalise and require the result to stay under the
// canonical root (so "..", "%2e%2e", backslashes, NUL and symlinks that leave
// the root are all refused, whatever their spelling).

#include <filesystem>
#include <string>
#include <string_view>

namespace clicker::web {

enum class Resolution { ok, bad_request, not_found };

struct ResolvedFile {
    Resolution status = Resolution::not_found;
    std::filesystem::path path; // canonical, set when status == ok
};

// Percent-decodes a URL path. Returns false for malformed escapes.
[[nodiscard]] bool percent_decode(std::string_view in, std::string& out);

// canonical_root must be std::filesystem::canonical of the web folder.
// A target ending in '/' names that folder's index.html.
[[nodiscard]] ResolvedFile resolve_static_path(const std::filesystem::path& canonical_root, std::string_view target);

// The Content-Type for a file name (text types carry charset=utf-8).
[[nodiscard]] std::string_view mime_type(const std::filesystem::path& file);

} // namespace clicker::web
