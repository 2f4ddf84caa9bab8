#pragma once
// Dispatching one request: a registered route, else the table's fallback
// (the static site), else 404.

#include "server/http/request.hpp"
#include "server/http/route_table.hpp"

#include <filesystem>
#include <string_view>

namespace clicker::web {

[[nodiscard]] bool is_websocket_endpoint(std::string_view target);

// The static front end under `web_root` (canonical) as a fallback handler:
// GET and HEAD of its files, web/researcher/ never (only the researcher
// routes serve it, behind sign-in). `mturk_pages`: HTML may post a form to
// MTurk (its CSP allows that one form action).
[[nodiscard]] SyncHandler static_site(std::filesystem::path web_root, bool mturk_pages);

// Answers through `respond`, exactly once. Never throws: an unexpected error
// becomes a 500 and is logged.
void handle_request(const RouteTable& routes, Request&& request, Respond respond);

} // namespace clicker::web
