#pragma once
// What the researcher routes share: the signed-in sessions, the sign-in rate
// limit, the study this server runs, the export jobs, the plot cache and a
// small worker pool for everything slow (password hashing, database reads,
// exports), so no I/O thread ever waits. Owned by the route handlers
// (shared_ptr), so it lives as long as the route table.

#include "server/auth/sign_in_limiter.hpp"
#include "server/auth/sign_in_sessions.hpp"
#include "server/researcher/export_jobs.hpp"
#include "server/study/study.hpp"

#include <boost/asio/thread_pool.hpp>
#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <map>
#include <mutex>
#include <string>

namespace clicker::storage {
class Writer;
}

namespace clicker::researcher {

// The plots' data is recomputed at most this often per study: blocks.csv
// reads every step, and several open dashboards poll.
inline constexpr std::int64_t plot_cache_us = 4LL * 1000 * 1000;

struct PlotCache {
    std::mutex mutex;
    std::map<std::string, std::pair<std::int64_t, nlohmann::json>> by_study; // study -> (computed at, data)
};

struct ResearcherArea {
    std::filesystem::path db_file;
    std::filesystem::path web_root; // canonical
    const study::Study* study = nullptr; // the served study (ServerContext owns it)
    storage::Writer* writer = nullptr;
    auth::SignInSessions sessions;
    auth::SignInLimiter limiter;
    ExportJobs jobs;
    PlotCache plots;
    // Two threads: one long export never starves the dashboard's reads.
    boost::asio::thread_pool pool{2};
};

} // namespace clicker::researcher
