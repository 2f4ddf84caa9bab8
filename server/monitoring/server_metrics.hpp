#pragma once
// What `GET /metrics` reports about a running `clicker serve`: requests,
// connections, live training sessions, how late steps go out, the database
// writer's queue, commit times and failed writes. Read from the counters the
// server keeps anyway (net::ServerCounters, the step-lateness histogram, the
// writer's stats); nothing about any participant.

#include <string>

namespace clicker::net {
struct ServerContext;
}

namespace clicker::monitoring {

[[nodiscard]] std::string server_metrics(const net::ServerContext& context);

} // namespace clicker::monitoring
