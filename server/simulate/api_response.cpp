#include "server/simulate/api_response.hpp"

namespace clicker::simulate {

namespace http = boost::beast::http;

ApiResponse api_response_of(const http::response<http::string_body>& res)
{
    ApiResponse r;
    r.status = static_cast<int>(res.result_int());
    r.body = nlohmann::json::parse(res.body(), nullptr, false);
    if (const auto it = res.find(http::field::set_cookie); it != res.end()) {
        const std::string set(it->value());
        r.cookie = set.substr(0, set.find(';'));
    }
    return r;
}

boost::beast::http::request<boost::beast::http::string_body>
api_request(boost::beast::http::verb method, const std::string& target, const std::string& body,
            const std::string& cookie, const std::string& host, bool keep_alive)
{
    http::request<http::string_body> req{method, target, 11};
    req.set(http::field::host, host);
    req.set(http::field::user_agent, "clicker-simulate");
    if (!cookie.empty()) {
        req.set(http::field::cookie, cookie);
    }
    if (!body.empty()) {
        req.set(http::field::content_type, "application/json");
        req.body() = body;
    }
    req.keep_alive(keep_alive);
    req.prepare_payload();
    return req;
}

} // namespace clicker::simulate
