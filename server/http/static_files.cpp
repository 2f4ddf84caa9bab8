#include "server/http/static_files.hpp"

#include <algorithm>
#include <array>
#include <system_error>
#include <utility>

namespace clicker::web {

namespace {

constexpr std::size_t max_target_length = 1024;

int hex_value(char c)
{
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

// True when `inner` is `root` or lies below it, comparing whole components
// (so /srv/web-evil is not under /srv/web).
bool is_within(const std::filesystem::path& root, const std::filesystem::path& inner)
{
    auto [root_end, _] = std::mismatch(root.begin(), root.end(), inner.begin(), inner.end());
    return root_end == root.end();
}

} // namespace

bool percent_decode(std::string_view in, std::string& out)
{
    out.clear();
    out.reserve(in.size());
    for (std::size_t i = 0; i < in.size(); ++i) {
        if (in[i] != '%') {
            out.push_back(in[i]);
            continue;
        }
        if (i + 2 >= in.size()) {
            return false;
        }
        const int hi = hex_value(in[i + 1]);
        const int lo = hex_value(in[i + 2]);
        if (hi < 0 || lo < 0) {
            return false;
        }
        out.push_back(static_cast<char>(hi * 16 + lo));
        i += 2;
    }
    return true;
}

ResolvedFile resolve_static_path(const std::filesystem::path& canonical_root, std::string_view target)
{
    if (target.size() > max_target_length || target.empty() || target.front() != '/') {
        return {Resolution::bad_request, {}};
    }
    // The query string and fragment never name a file.
    target = target.substr(0, target.find_first_of("?#"));
    std::string decoded;
    if (!percent_decode(target, decoded)) {
        return {Resolution::bad_request, {}};
    }
    // NUL ends C strings and backslash is a separator elsewhere: neither has a
    // place in our file names, so either is a sign of an attack.
    if (decoded.find('\0') != std::string::npos || decoded.find('\\') != std::string::npos) {
        return {Resolution::bad_request, {}};
    }
    std::string relative = decoded.substr(1);
    if (relative.empty() || relative.back() == '/') {
        relative += "index.html";
    }
    // canonical, not weakly_canonical: the file must exist, and every
    // component is resolved on disk. (weakly_canonical stops at the first
    // missing component and normalises the rest lexically, so
    // "/missing/../link" kept a symlink that leaves the root unresolved:
    // found by tests/fuzz/fuzz_static_path.)
    std::error_code ec;
    const std::filesystem::path candidate = std::filesystem::canonical(canonical_root / relative, ec);
    if (ec || !is_within(canonical_root, candidate)) {
        return {Resolution::not_found, {}};
    }
    if (!std::filesystem::is_regular_file(candidate, ec) || ec) {
        return {Resolution::not_found, {}};
    }
    return {Resolution::ok, candidate};
}

std::string_view mime_type(const std::filesystem::path& file)
{
    static constexpr std::array<std::pair<std::string_view, std::string_view>, 13> types{{
        {".html", "text/html; charset=utf-8"},
        {".js", "text/javascript; charset=utf-8"},
        {".mjs", "text/javascript; charset=utf-8"},
        {".css", "text/css; charset=utf-8"},
        {".json", "application/json"},
        {".svg", "image/svg+xml"},
        {".png", "image/png"},
        {".jpg", "image/jpeg"},
        {".jpeg", "image/jpeg"},
        {".ico", "image/x-icon"},
        {".woff2", "font/woff2"},
        {".txt", "text/plain; charset=utf-8"},
        {".map", "application/json"},
    }};
    const std::string ext = file.extension().string();
    for (const auto& [e, type] : types) {
        if (ext == e) {
            return type;
        }
    }
    return "application/octet-stream";
}

} // namespace clicker::web
