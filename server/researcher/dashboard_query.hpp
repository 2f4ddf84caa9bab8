#pragma once
// The dashboard's snapshot of a study database, read on a read-only
// connection (never the writer's): per study, its sessions, steps and
// feedback; and the sessions that sent a step recently ("live").

#include <nlohmann/json.hpp>

#include <cstdint>

namespace SQLite {
class Database;
}

namespace clicker::researcher {

// A session counts as live when its last step went out less than this ago.
inline constexpr std::int64_t live_window_us = 30LL * 1000 * 1000;

// Reads one consistent snapshot. Tables a later migration adds are used
// when they exist, so the same code runs on every schema version.
[[nodiscard]] nlohmann::json dashboard_snapshot(SQLite::Database& db, std::int64_t now_us);

} // namespace clicker::researcher
