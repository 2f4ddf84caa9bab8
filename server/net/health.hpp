#pragma once
// The server's health. GET /healthz answers everyone with {"status"} only:
// "ok", or "degraded" with 503 while the database writer fails or rows a
// session held back for a retry are not stored yet; a stranger learns neither
// the version nor the counters. The full report (version, study, connections,
// writer, live training) is for signed-in researchers
// (GET /api/researcher/health, which gets health_report as a function).

#include "server/http/route_table.hpp"

#include <nlohmann/json.hpp>

namespace clicker::net {

struct ServerContext;

[[nodiscard]] bool healthy(const ServerContext& context);
[[nodiscard]] nlohmann::json health_report(const ServerContext& context);

// `context` must outlive the route table.
void add_health_route(web::RouteTable& routes, const ServerContext& context);

} // namespace clicker::net
