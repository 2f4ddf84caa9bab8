#pragma once
// The dashboard's list of one study's participants, for the researcher
// only (it shows panel ids): newest first, with state, condition, how long
// they took, their attention checks and screenings, and the panel's bulk
// lists (Prolific's "Bulk approve" takes ids one per line):
//   approve: completed;  screened_out: paid through the screen-out code;
//   return:  declined, abandoned or excluded (ask them to return the submission).
// Withdrawn participants are in none of it: their rows are gone.

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>

namespace SQLite {
class Database;
}

namespace clicker::researcher {

inline constexpr int participant_list_limit = 500;

// {"study", "total", "shown", "participants": [{participant_id, source, external_id, status,
//  condition, phase, created_us, finished_us, duration_s, attention: {asked, passed},
//  screenings: [{kind, passed}], requirements_unmet}], "lists": {"approve": [...], ...}}
// `status` empty: every state.
[[nodiscard]] nlohmann::json participant_list(SQLite::Database& db, const std::string& study,
                                              const std::string& status, std::int64_t now_us);

} // namespace clicker::researcher
