#pragma once
// What `GET /metrics` reports about a running `clicker serve`: requests,
// connections, live training sessions, how late steps go out, the database
// writer's queue, commit times and failed writes. Read from the counters the
// server keeps anyway (net::ServerCounters, the step-lateness histogram, the
// writer's stats); nothing about any participant.

#include "server/monitoring/prometheus_text.hpp"

#include <string>

namespace clicker::net {
struct ServerContext;
}
namespace clicker::session {
class LatenessHistogram;
}

namespace clicker::monitoring {

[[nodiscard]] std::string server_metrics(const net::ServerContext& context);

// The sessions' step-lateness histogram in seconds, with the buckets it
// describes itself with (they may change).
[[nodiscard]] Histogram step_lateness(const session::LatenessHistogram& lateness);

} // namespace clicker::monitoring
