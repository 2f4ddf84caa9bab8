#pragma once
// The HTTP routes: a table of {path, handler}; anything else is a static file.

#include "server/http/request.hpp"

#include <boost/beast/http.hpp>

#include <string_view>

namespace clicker::net {
struct ServerContext;
}

namespace clicker::web {



[[nodiscard]] bool is_websocket_endpoint(std::string_view target);

// Never throws: an unexpected error becomes a 500 and is logged.
[[nodiscard]] boost::beast::http::message_generator handle_request(net::ServerContext& context, Request&& request);

} // namespace clicker::web
