#include "server/researcher/protected_files.hpp"

#include "server/http/responses.hpp"
#include "server/http/static_files.hpp"

namespace clicker::researcher {

namespace http = boost::beast::http;

bool is_public_researcher_file(std::string_view relative_path)
{
    return relative_path == "sign-in.html" || relative_path == "sign_in.js" || relative_path == "researcher.css";
}

std::optional<std::filesystem::path> file_under(const std::filesystem::path& folder, std::string_view relative_target)
{
    std::error_code ec;
    const auto root = std::filesystem::canonical(folder, ec);
    if (ec) {
        return std::nullopt;
    }
    const web::ResolvedFile file = web::resolve_static_path(root, "/" + std::string(relative_target));
    if (file.status != web::Resolution::ok) {
        return std::nullopt;
    }
    return file.path;
}

http::message_generator file_response(const web::Request& request, const std::filesystem::path& file, http::status status)
{
    http::file_body::value_type body;
    boost::beast::error_code ec;
    body.open(file.c_str(), boost::beast::file_mode::scan, ec);
    if (ec) {
        return web::text_response(http::status::not_found, request.version(), request.keep_alive(), "not found\n");
    }
    const auto size = body.size();
    http::response<http::file_body> res{std::piecewise_construct, std::make_tuple(std::move(body)),
                                        std::make_tuple(status, request.version())};
    web::add_security_headers(res);
    res.set(http::field::content_type, web::mime_type(file));
    res.set(http::field::cache_control, "no-store");
    res.content_length(size);
    res.keep_alive(request.keep_alive());
    return res;
}

} // namespace clicker::researcher
