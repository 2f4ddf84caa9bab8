#pragma once
// What every connection of a running server shares: the web root, the study,
// the database writer and counters for /healthz. Owned by `clicker serve`,
// outlives every session.

#include "server/http/route_table.hpp"
#include "server/net/beast.hpp"
#include "server/net/connection_table.hpp"
#include "server/net/participant_rates.hpp"
#include "server/session/session_host.hpp"
#include "server/study/study.hpp"

#include <atomic>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

namespace clicker::storage {
class Writer;
}

namespace clicker::flow {
class TrainingGateway;
}

namespace clicker::net {

struct ServerCounters {
    std::atomic<std::int64_t> http_requests{0}; // handed to web::handle_request (WebSocket upgrades not)
    std::atomic<std::int64_t> open_connections{0};
    std::atomic<std::int64_t> messages_rejected{0};
    std::atomic<std::int64_t> write_failures{0};
};

struct ServerContext {
    std::filesystem::path web_root; // canonical
    std::filesystem::path db_file;
    // The path the browser sees in front of this server's own paths when a
    // proxy strips it (serve --path-prefix, e.g. "/s/need-for-speed/");
    // cookies are scoped to it, so studies behind one host keep apart.
    std::string path_prefix = "/";
    study::Study study;
    storage::Writer* writer = nullptr;
    flow::TrainingGateway* training_gateway = nullptr; // the study engine's flow (set by clicker serve)
    web::RouteTable routes; // filled before the listener starts, read-only after
    std::chrono::steady_clock::time_point started = std::chrono::steady_clock::now();
    ServerCounters counters;
    // Open connections by address, with their caps (net/connection_table.hpp;
    // clicker serve configures it before listening), and every participant's
    // WebSocket rates (shared by their connections).
    ConnectionTable connections{counters.open_connections};
    ParticipantRates participant_rates;
    // Live training (server/session): set up by clicker serve or simulate
    // once the writer and the study engine exist.
    std::unique_ptr<session::SessionHost> sessions;
};

} // namespace clicker::net
