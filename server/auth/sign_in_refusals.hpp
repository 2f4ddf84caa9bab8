#pragma once
// Refused sign-in attempts (over the rate limit, or while the password
// checks are busy), counted in memory: a flood costs neither a row nor a log
// line per attempt. Each window that had refusals becomes one summary
// (written as one researcher_sign_in_refusals row and one log line).
// Memory is bounded: at most max_keys addresses and names are told apart,
// the rest are only counted. Thread-safe.

#include <cstddef>
#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <string>

namespace SQLite {
class Database;
}

namespace clicker::auth {

struct RefusalSummary {
    std::int64_t window_start_us = 0;
    std::int64_t window_end_us = 0;
    std::int64_t refused = 0;
    std::size_t addresses = 0; // distinct (up to max_keys)
    std::size_t names = 0;     // distinct (up to max_keys)
    std::string top_address;
    std::int64_t top_address_refused = 0;
};

class SignInRefusals {
public:
    static constexpr std::size_t max_keys = 10000;

    explicit SignInRefusals(std::int64_t window_us = 60LL * 1000 * 1000) : window_us_(window_us) {}

    void record(const std::string& name, const std::string& address, std::int64_t now_us);
    // The current window's summary once `now_us` is past its end (or at once
    // with `flush`, at shutdown); nullopt when it had no refusals.
    [[nodiscard]] std::optional<RefusalSummary> take(std::int64_t now_us, bool flush = false);

private:
    const std::int64_t window_us_;
    std::mutex mutex_;
    std::int64_t start_us_ = -1; // no window open
    std::int64_t refused_ = 0;
    std::map<std::string, std::int64_t> by_address_;
    std::set<std::string> names_;
};

// The summary as a row of researcher_sign_in_refusals (inside a Writer job).
void record_refusals(SQLite::Database& db, const RefusalSummary& summary);

} // namespace clicker::auth
