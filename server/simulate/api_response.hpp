#pragma once
// A participant API request as a page sends it, and what a simulated page
// reads from the answer, however it travels (in process or over the
// network): status, JSON body, cookie.

#include <boost/beast/http/message.hpp>
#include <boost/beast/http/string_body.hpp>

#include <nlohmann/json.hpp>

#include <string>

namespace clicker::simulate {

struct ApiResponse {
    int status = 0;       // 0: no answer (the connection failed or the answer did not parse)
    nlohmann::json body;  // discarded (is_discarded) if the answer was not JSON
    std::string cookie;   // "name=value" from Set-Cookie, empty if none was set
};

// The request a page makes: the cookie if it has one, a JSON body if any.
[[nodiscard]] boost::beast::http::request<boost::beast::http::string_body>
api_request(boost::beast::http::verb method, const std::string& target, const std::string& body,
            const std::string& cookie, const std::string& host, bool keep_alive);

// Never throws: a body that is not JSON gives a discarded `body`.
[[nodiscard]] ApiResponse api_response_of(const boost::beast::http::response<boost::beast::http::string_body>& res);

} // namespace clicker::simulate
