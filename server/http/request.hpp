#pragma once
// The request type shared by the HTTP router and the WebSocket upgrade.

#include <boost/beast/http.hpp>

namespace clicker::web {
using Request = boost::beast::http::request<boost::beast::http::string_body>;
}
