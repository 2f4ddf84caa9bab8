#pragma once
// What the researcher routes share: the signed-in sessions, the sign-in rate
// limits and refusal counts, the password-check thread, the study this
// server runs, the export jobs, the plot cache and a small worker pool for
// everything else that is slow (database reads, exports), so no I/O thread
// ever waits. Owned by the route handlers
// (shared_ptr), so it lives as long as the route table.

#include "server/auth/hash_queue.hpp"
#include "server/auth/sign_in_limiter.hpp"
#include "server/auth/sign_in_refusals.hpp"
#include "server/auth/sign_in_sessions.hpp"
#include "server/researcher/export_jobs.hpp"
#include "server/logging/log_throttle.hpp"
#include "server/researcher/private_temp_dir.hpp"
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
    auth::SignInLimiter limiter;                       // per (name, address): 3 a minute
    auth::SignInLimiter address_limiter{20};           // per address, whatever the names: 20 a minute
    auth::SignInRefusals refusals;                     // refused attempts: one summary row a minute
    logging::LogThrottle sign_in_log;                      // one line per wrong password, at most 5 per 10 s
    // Password checks, on their own thread (never behind an export or the
    // dashboard's reads on the pool, never more than four waiting).
    auth::HashQueue hashing{4};
    PrivateTempDir export_files{"clicker-exports"}; // before jobs: outlives the files they name
    ExportJobs jobs;
    PlotCache plots;
    // Two threads: one long export never starves the dashboard's reads.
    boost::asio::thread_pool pool{2};
};

} // namespace clicker::researcher
