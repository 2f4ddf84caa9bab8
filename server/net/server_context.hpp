#pragma once
// What every connection of a running server shares: the web root, the study,
// the database writer and counters for /healthz. Owned by `clicker serve`,
// outlives every session.

#include "server/http/route_table.hpp"
#include "server/net/beast.hpp"
#include "server/session/id_source.hpp"
#include "server/session/lateness_histogram.hpp"
#include "server/session/session_registry.hpp"
#include "server/training/plan_cache.hpp"
#include "server/study/study.hpp"

#include <atomic>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <string>

namespace clicker::storage {
class Writer;
}

namespace clicker::flow {
class TrainingGateway;
}

namespace clicker::net {

struct ServerCounters {
    std::atomic<std::int64_t> http_requests{0}; // answered by web::handle_request (WebSocket upgrades not)
    std::atomic<std::int64_t> open_connections{0};
    std::atomic<std::int64_t> sessions_started{0};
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
    // Live training (server/session): the sessions by participant block, the
    // shared planning precompute with its pool, the step-lateness histogram
    // for /healthz, and the executor whose strands the sessions run on.
    session::SessionRegistry training_sessions;
    training::PlanCache plans{1};
    session::LatenessHistogram step_lateness;
    asio::any_io_executor session_executor;
    // New sessions' ids; null: the system's random source (clicker simulate
    // --seed sets a seeded one, so a seed writes the same rows).
    session::IdSource* ids = nullptr;
};

} // namespace clicker::net
