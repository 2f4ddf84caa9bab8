#pragma once
// The dashboard's snapshot of the study database, read in one read
// transaction on a read-only connection (never the writer's): every study
// with its participants by state, cell fill and funnel
// (study_overview.hpp), the live participants (live_participants.hpp), and
// which plots the served study gets (plot_data.hpp).

#include "server/study/study.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>

namespace SQLite {
class Database;
}

namespace clicker::researcher {

// {"generated_us","schema_version","served","plots":[kinds],"studies":[...],"live":[...]}.
// A database without the participant tables (0002) gives empty lists.
[[nodiscard]] nlohmann::json dashboard_snapshot(SQLite::Database& db, const study::Study& served, std::int64_t now_us);

} // namespace clicker::researcher
