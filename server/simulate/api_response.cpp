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

} // namespace clicker::simulate
