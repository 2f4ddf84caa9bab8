#include "server/auth/sign_in_refusals.hpp"

#include <SQLiteCpp/Database.h>
#include <SQLiteCpp/Statement.h>

namespace clicker::auth {

void SignInRefusals::record(const std::string& name, const std::string& address, std::int64_t now_us)
{
    std::lock_guard lock(mutex_);
    if (start_us_ < 0) {
        start_us_ = now_us;
    }
    ++refused_;
    if (const auto it = by_address_.find(address); it != by_address_.end()) {
        ++it->second;
    } else if (by_address_.size() < max_keys) {
        by_address_.emplace(address, 1);
    }
    if (names_.size() < max_keys) {
        names_.insert(name);
    }
}

std::optional<RefusalSummary> SignInRefusals::take(std::int64_t now_us, bool flush)
{
    std::lock_guard lock(mutex_);
    if (start_us_ < 0 || (!flush && now_us < start_us_ + window_us_)) {
        return std::nullopt;
    }
    RefusalSummary s;
    s.window_start_us = start_us_;
    s.window_end_us = now_us;
    s.refused = refused_;
    s.addresses = by_address_.size();
    s.names = names_.size();
    for (const auto& [address, n] : by_address_) {
        if (n > s.top_address_refused) {
            s.top_address = address;
            s.top_address_refused = n;
        }
    }
    start_us_ = -1;
    refused_ = 0;
    by_address_.clear();
    names_.clear();
    return s;
}

void record_refusals(SQLite::Database& db, const RefusalSummary& s)
{
    SQLite::Statement insert(db, "INSERT OR REPLACE INTO researcher_sign_in_refusals (window_start_us, window_end_us, "
                                 "refused, addresses, names, top_address, top_address_refused) VALUES (?,?,?,?,?,?,?)");
    insert.bind(1, static_cast<std::int64_t>(s.window_start_us));
    insert.bind(2, static_cast<std::int64_t>(s.window_end_us));
    insert.bind(3, static_cast<std::int64_t>(s.refused));
    insert.bind(4, static_cast<std::int64_t>(s.addresses));
    insert.bind(5, static_cast<std::int64_t>(s.names));
    insert.bind(6, s.top_address);
    insert.bind(7, static_cast<std::int64_t>(s.top_address_refused));
    insert.exec();
}

} // namespace clicker::auth
