#include "server/http/origin.hpp"

#include <string>
#include <string_view>

namespace clicker::web {

namespace http = boost::beast::http;

bool same_origin(const Request& request)
{
    const auto origin = request[http::field::origin];
    if (origin.empty()) {
        return true;
    }
    const auto host = request[http::field::host];
    const std::string_view o(origin.data(), origin.size());
    const std::string h(host.data(), host.size());
    return !h.empty() && (o == "http://" + h || o == "https://" + h);
}

} // namespace clicker::web
