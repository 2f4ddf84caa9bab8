#pragma once
// A participant who withdraws has every row of their research data deleted,
// in one transaction, from every table that holds any: the rows keyed by
// their participant id and the rows of their training sessions. The tables
// are found in the schema itself (each table with a participant_id or
// session_id column), so a table a later migration adds is covered without
// anyone remembering to list it here. What remains is a tombstone in
// `withdrawals` (study, time, reason, who; no id, no data).
//
// These functions only touch the database. In a running server the flow
// engine calls them on the writer thread, after it has ended the live
// session (FlowEngine::withdraw); offline, clicker admin calls them holding
// the database lock.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

namespace SQLite {
class Database;
}

namespace clicker::withdrawal {

// Whom to withdraw: a research UUID, or a panel id (of one source, within
// one study when `study` is set).
struct Target {
    std::string participant_id;
    std::string external_id;
    std::string source = "prolific";
    std::string study; // empty: any study (an external id must then be in only one)
};

// A participant found for a target.
struct Found {
    std::string participant_id;
    std::string study;
    std::string status;
    int cell = -1; // -1: not assigned yet
};

// The participant `target` names, or nullopt with `problem` set (none, or a
// panel id in several studies).
[[nodiscard]] std::optional<Found> find_participant(SQLite::Database& db, const Target& target, std::string& problem);

// Deletes every row of `participant_id` (and of their training sessions) and
// writes the tombstone. Call inside a transaction. Returns the rows deleted.
std::size_t erase_participant(SQLite::Database& db, const Found& who, const std::string& reason,
                              const std::string& withdrawn_by, std::int64_t now_us);

// The longest reason kept; a longer one is refused, not cut.
inline constexpr std::size_t max_reason_length = 500;

} // namespace clicker::withdrawal
