#pragma once
// The participants the dashboard shows as live: active, and seen (a flow
// request, a drawn step or a clock sample) within live_window_us. Per
// participant: phase, condition, the open block and its steps, last seen and
// connection quality from the block's clock samples and steps: the median
// round trip and the spread (max - min) of the clock offset over the newest
// samples, and the mean and largest step lateness (sent - scheduled) over the
// newest steps. Never an
// external ID: the participant appears by the first 8 characters of its
// random UUID.

#include "server/study/study.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>

namespace SQLite {
class Database;
}

namespace clicker::researcher {

inline constexpr std::int64_t live_window_us = 60LL * 1000 * 1000;
// Connection quality looks at the newest samples only, so a bad minute
// earlier in a block does not hide a good connection now (and vice versa).
inline constexpr int recent_clock_samples = 5;
inline constexpr int recent_steps = 50;

// `served` names the phases of its own participants (their flow is a pure
// function of study, cell and seed); other studies' show the phase index.
[[nodiscard]] nlohmann::json live_participants(SQLite::Database& db, const study::Study& served, std::int64_t now_us);

} // namespace clicker::researcher
