#pragma once
// `clicker simulate --connect ws://HOST:PORT`: the same simulated participants
// in real time against a running `clicker serve`, over HTTP and WebSockets
// as browsers (this is also the load generator). The database is the
// server's; the client loads the study only for its environments (the
// simulated humans' judges) and checks it is the study the server runs.

#include "server/simulate/load_stats.hpp"
#include "server/simulate/simulation.hpp"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>

namespace clicker::simulate {

struct NetworkOptions {
    std::string host;
    std::string port;
    double arrivals_per_second = 0.5; // Poisson arrivals at this rate
    int threads = 2;                  // client I/O threads
    // A researcher account of the server: with it the run signs in and reads
    // the full health report (/api/researcher/health: the study's name, the
    // writer, the server's own lateness) before and after; without it only
    // the public /healthz status, so the server's side is not reported.
    std::string researcher;
    std::string password;
};

// "ws://HOST:PORT" (an optional trailing "/"), or nullopt.
[[nodiscard]] std::optional<NetworkOptions> parse_connect_url(const std::string& url);

// The server's own step send lateness (due -> handed to the connection)
// over the run, from the difference of the health report's fine histograms
// before and after: each quantile is the upper bound of the fine bucket that
// holds it, at most 6.25% above the true value (session::LatenessHistogram).
struct ServerLateness {
    std::int64_t steps = 0;
    std::int64_t p50_us = 0;
    std::int64_t p99_us = 0;
    std::int64_t p999_us = 0;
    std::int64_t max_us = 0; // the largest since the server started (the report keeps no maximum per run)
};

// The run's lateness from two health reports (exposed for its unit test).
[[nodiscard]] ServerLateness lateness_between(const nlohmann::json& before, const nlohmann::json& after);

struct NetworkSimulationResult {
    // virtual_seconds is real time here; write_jobs and transactions are the
    // server's writer over the run (from its health report); cell_fill is
    // left empty (the dashboard shows it).
    SimulationResult run;
    LoadReport load;
    bool server_side = false;                  // the health report was read (NetworkOptions::researcher)
    ServerLateness server_lateness;
    std::int64_t server_rejected_messages = 0; // messages_rejected over the run (rate limits, refusals)
    std::int64_t server_failed_writes = 0;     // db.failed_jobs over the run
};

// Throws std::runtime_error for a study that does not load, a server that
// cannot be reached, a refused sign-in, or a server running another study.
[[nodiscard]] NetworkSimulationResult run_network_simulation(const SimulationConfig& config, const NetworkOptions& options,
                                                             const std::function<void(int done, int total)>& progress = {});

} // namespace clicker::simulate
