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
#include <set>
#include <string>

namespace clicker::storage {
class Writer;
}

namespace clicker::researcher {

// The plots' data is recomputed at most every plot_cache_us per study, and
// never more often than plot_recompute_factor times its last computation
// took: blocks.csv reads every step (about 4 s for a million on the shared
// box), and a live study must not spend a core on its dashboard.
inline constexpr std::int64_t plot_cache_us = 4LL * 1000 * 1000;
inline constexpr std::int64_t plot_recompute_factor = 10;

// While one request recomputes a study's plot data, the others get the
// previous data instead of starting the same work again.
struct PlotCache {
    std::mutex mutex;
    std::map<std::string, std::pair<std::int64_t, nlohmann::json>> by_study; // study -> (computed at, data)
    std::set<std::string> computing;
};

struct ResearcherArea {
    std::filesystem::path db_file;
    std::filesystem::path web_root; // canonical
    const study::Study* study = nullptr; // the served study (ServerContext owns it)
    storage::Writer* writer = nullptr;
    std::string cookie_path = "/"; // the server's path prefix (serve --path-prefix)
    auth::SignInSessions sessions;
    auth::SignInLimiter limiter;
    ExportJobs jobs;
    PlotCache plots;
    // Two threads: one long export never starves the dashboard's reads.
    boost::asio::thread_pool pool{2};
};

} // namespace clicker::researcher
