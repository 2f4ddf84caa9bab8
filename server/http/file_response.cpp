#include "server/http/file_response.hpp"

#include "server/http/responses.hpp"
#include "server/http/static_files.hpp"

namespace clicker::web {

namespace http = boost::beast::http;

http::message_generator file_response(const Request& req, const std::filesystem::path& file, std::string_view csp)
{
    http::file_body::value_type body;
    boost::beast::error_code ec;
    body.open(file.c_str(), boost::beast::file_mode::scan, ec);
    if (ec) {
        return text_response(http::status::not_found, req.version(), req.keep_alive(), "not found\n");
    }
    const auto size = body.size();
    const auto type = mime_type(file);
    if (req.method() == http::verb::head) {
        http::response<http::empty_body> res{http::status::ok, req.version()};
        add_security_headers(res);
        res.set("Content-Security-Policy", csp);
        res.set(http::field::content_type, type);
        res.content_length(size);
        res.keep_alive(req.keep_alive());
        return res;
    }
    http::response<http::file_body> res{std::piecewise_construct, std::make_tuple(std::move(body)),
                                        std::make_tuple(http::status::ok, req.version())};
    add_security_headers(res);
    res.set("Content-Security-Policy", csp);
    res.set(http::field::content_type, type);
    // Pages change with each release; "no-cache" revalidates instead of
    // serving a stale module next to a new one.
    res.set(http::field::cache_control, "no-cache");
    res.content_length(size);
    res.keep_alive(req.keep_alive());
    return res;
}

} // namespace clicker::web
