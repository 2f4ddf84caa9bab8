#pragma once
// What a simulated page reads from a participant API answer, however it
// arrived (in process or over the network): status, JSON body, cookie.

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

// Never throws: a body that is not JSON gives a discarded `body`.
[[nodiscard]] ApiResponse api_response_of(const boost::beast::http::response<boost::beast::http::string_body>& res);

} // namespace clicker::simulate
