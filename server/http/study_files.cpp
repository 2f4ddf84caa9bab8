#include "server/http/study_files.hpp"

#include "server/http/file_response.hpp"
#include "server/http/responses.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <string>
#include <system_error>

namespace clicker::web {

namespace http = boost::beast::http;

namespace {

// Images need no script, style or plugins: nothing at all but themselves.
constexpr std::string_view image_csp = "default-src 'none'; img-src 'self'; frame-ancestors 'none'; sandbox";

http::message_generator study_image(const std::filesystem::path& study_folder, Request&& req)
{
    std::error_code ec;
    const std::filesystem::path folder = std::filesystem::canonical(study_folder, ec);
    if (ec) {
        return text_response(http::status::not_found, req.version(), req.keep_alive(), "not found\n");
    }
    const ResolvedFile file = resolve_study_image(folder, req.target());
    if (file.status == Resolution::bad_request) {
        return text_response(http::status::bad_request, req.version(), req.keep_alive(), "bad request path\n");
    }
    if (file.status != Resolution::ok) {
        return text_response(http::status::not_found, req.version(), req.keep_alive(), "not found\n");
    }
    return file_response(req, file.path, image_csp);
}

} // namespace

bool is_study_image(const std::filesystem::path& file)
{
    static constexpr std::array<std::string_view, 5> types{".png", ".jpg", ".jpeg", ".gif", ".webp"};
    std::string ext = file.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return std::find(types.begin(), types.end(), ext) != types.end();
}

ResolvedFile resolve_study_image(const std::filesystem::path& canonical_study_folder, std::string_view target)
{
    if (target.substr(0, study_files_prefix.size()) != study_files_prefix) {
        return {Resolution::not_found, {}};
    }
    // Keep the '/' that starts the path inside the folder.
    const std::string_view inner = target.substr(study_files_prefix.size() - 1);
    if (inner == "/" || inner.substr(0, 2) == "/?") {
        return {Resolution::not_found, {}}; // the folder itself is no image (and has no index)
    }
    ResolvedFile file = resolve_static_path(canonical_study_folder, inner);
    if (file.status == Resolution::ok && !is_study_image(file.path)) {
        return {Resolution::not_found, {}};
    }
    return file;
}

void add_study_file_routes(RouteTable& table, const std::filesystem::path& study_folder)
{
    for (const auto verb : {http::verb::get, http::verb::head}) {
        table.add_sync(verb, std::string(study_files_prefix),
                       [study_folder](Request&& req) { return study_image(study_folder, std::move(req)); }, true);
    }
}

} // namespace clicker::web
