#pragma once
// Dispatching one request: a registered route, else a static file.

#include "server/http/request.hpp"
#include "server/http/route_table.hpp"

#include <string_view>

namespace clicker::net {
struct ServerContext;
}

namespace clicker::web {

[[nodiscard]] bool is_websocket_endpoint(std::string_view target);

// The routes every server has (/healthz, the study folder's images under /study/).
void add_core_routes(RouteTable& table);

// Answers through `respond`, exactly once. Never throws: an unexpected error
// becomes a 500 and is logged.
void handle_request(net::ServerContext& context, Request&& request, Respond respond);

} // namespace clicker::web
