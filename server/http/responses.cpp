#include "server/http/responses.hpp"

namespace clicker::web {

namespace http = boost::beast::http;

http::response<http::string_body> text_response(http::status status, unsigned version, bool keep_alive,
                                                std::string body, std::string_view content_type)
{
    http::response<http::string_body> res{status, version};
    add_security_headers(res);
    res.set(http::field::content_type, content_type);
    res.set(http::field::cache_control, "no-store");
    res.keep_alive(keep_alive);
    res.body() = std::move(body);
    res.prepare_payload();
    return res;
}

} // namespace clicker::web
