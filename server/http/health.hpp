#pragma once
// The server's health. GET /healthz answers everyone with {"status"} only
// ("ok", or "degraded" with 503 while the database writer fails), so a
// stranger learns neither the version nor the counters; the full report
// (version, study, connections, writer, live training) is for signed-in
// researchers at GET /api/researcher/health.

#include <nlohmann/json.hpp>

namespace clicker::net {
struct ServerContext;
}

namespace clicker::web {

[[nodiscard]] bool healthy(const net::ServerContext& context);
[[nodiscard]] nlohmann::json health_report(const net::ServerContext& context);

} // namespace clicker::web
