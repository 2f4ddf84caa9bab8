#pragma once
// What the researcher routes share: the signed-in sessions, the sign-in rate
// limit and a small worker pool for everything slow (password hashing,
// database reads, exports), so no I/O thread ever waits. Owned by the route
// handlers (shared_ptr), so it lives as long as the route table.

#include "server/auth/sign_in_limiter.hpp"
#include "server/auth/sign_in_sessions.hpp"

#include <boost/asio/thread_pool.hpp>

#include <filesystem>

namespace clicker::storage {
class Writer;
}

namespace clicker::researcher {

struct ResearcherArea {
    std::filesystem::path db_file;
    std::filesystem::path web_root; // canonical
    storage::Writer* writer = nullptr;
    auth::SignInSessions sessions;
    auth::SignInLimiter limiter;
    // Two threads: one long export never starves the dashboard's reads.
    boost::asio::thread_pool pool{2};
};

} // namespace clicker::researcher
