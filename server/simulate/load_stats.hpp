#pragma once
// What a network run of `clicker simulate` measures as a load generator:
// HTTP requests and their latency, WebSocket messages each way, the step
// lateness the pages observed, and failures by kind. Thread-safe: the
// connections report from the client's I/O threads.

#include <atomic>
#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <vector>

namespace clicker::simulate {

struct Percentiles {
    std::size_t count = 0;
    double p50 = 0.0;
    double p95 = 0.0;
    double p99 = 0.0;
    double max = 0.0;
};

// Nearest-rank percentiles of `samples` (sorted in place); all zero when empty.
[[nodiscard]] Percentiles percentiles_of(std::vector<double>& samples);

struct LoadReport {
    std::int64_t requests = 0;           // HTTP requests answered (any status)
    std::int64_t ws_received = 0;        // WebSocket messages, server to pages
    std::int64_t ws_sent = 0;            // and pages to server
    std::int64_t ws_connections = 0;     // training sockets opened (handshake done)
    std::int64_t ws_reconnects = 0;      // pages that reconnected after a dropped socket (attempts)
    Percentiles http_latency_ms;         // connect + request + full answer
    Percentiles step_lateness_ms;        // see LoadStats::add_block_steps
    std::map<std::string, int> failures; // kind -> count
};

class LoadStats {
public:
    void add_request(double latency_ms);
    void add_ws_received() { ws_received_.fetch_add(1, std::memory_order_relaxed); }
    void add_ws_sent() { ws_sent_.fetch_add(1, std::memory_order_relaxed); }
    void add_ws_connection() { ws_connections_.fetch_add(1, std::memory_order_relaxed); }
    void add_ws_reconnect() { ws_reconnects_.fetch_add(1, std::memory_order_relaxed); }
    // One fixed-speed block's step arrivals: `offsets_ms[k]` is step k's
    // arrival minus k * T (T the block's interval). The protocol carries no
    // deadline, so each block's earliest offset stands for "on time" and a
    // step's lateness is its offset minus that: a lower bound on the true
    // lateness (network and server delay of the block's best step cancel).
    void add_block_steps(const std::vector<double>& offsets_ms);
    void add_failure(const std::string& kind);

    [[nodiscard]] LoadReport report() const;

private:
    mutable std::mutex mutex_;
    std::vector<double> latency_ms_;
    std::vector<double> lateness_ms_;
    std::map<std::string, int> failures_;
    std::atomic<std::int64_t> ws_received_{0};
    std::atomic<std::int64_t> ws_sent_{0};
    std::atomic<std::int64_t> ws_connections_{0};
    std::atomic<std::int64_t> ws_reconnects_{0};
};

} // namespace clicker::simulate
