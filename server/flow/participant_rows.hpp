#pragma once
// The rows of the participant flow (migrations/0002_participants.sql): one
// struct per write the flow engine makes, and the SQL that writes or reads
// them. The engine builds rows under its lock and hands them to the writer;
// only this file knows the columns. Every function runs inside a Writer job
// (or, for the reads, once at start-up).

#include "server/flow/participant.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace SQLite {
class Database;
}

namespace clicker::flow::rows {

// The writes of one transaction.
using Writes = std::vector<std::function<void(SQLite::Database&)>>;

// participants (+ external_ids when the panel gave an id): a new participant.
struct NewParticipant {
    std::string participant_id;
    std::string token_digest;
    std::string study;
    std::string source;
    std::uint64_t seed = 0;
    std::int64_t created_us = 0;
    std::string external_id; // empty: a direct link
    std::string study_ref;
    std::string session_ref;
    std::string return_to;
    int preview_cell = -1; // >= 0: a researcher's preview of that cell
};

// participants: where the participant is now.
struct Progress {
    std::string participant_id;
    std::string status;
    int current_phase = 0;
    int attempt = 0;
    std::int64_t now_us = 0;
    bool finished = false; // sets finished_us
};

// participants: the cell drawn at consent and the flow it resolved to.
struct Assignment {
    std::string participant_id;
    int cell = 0;
    std::string cell_label;
    std::string flow; // JSON text: {"cell", "orders"}
    std::int64_t assigned_us = 0;
};

// phase_results: an accepted submission or a block's outcome.
struct PhaseResult {
    std::string participant_id;
    int phase_index = 0;
    int attempt = 0;
    std::string phase_id;
    std::string phase_type;
    std::string outcome;
    nlohmann::json result;
    std::int64_t submitted_us = 0;
};

// flow_events: what happened to the participant, and when.
struct Event {
    std::string participant_id;
    std::int64_t at_us = 0;
    std::string event;
    int phase_index = 0;
    nlohmann::json detail;
};

// paste_events: pastes into a page's text fields (never the text).
struct Pastes {
    std::string participant_id;
    int phase_index = 0;
    nlohmann::json events; // [{"item", "t", "length"}]
};

// bonuses: the study's bonus rules evaluated at completion.
struct Bonus {
    std::string rule_id;
    std::string metric;
    std::optional<double> value;
    double threshold = 0;
    bool eligible = false;
    std::string amount;
    std::string currency;
    std::string reason;
};
struct Bonuses {
    std::string participant_id;
    std::vector<Bonus> bonuses;
    std::int64_t evaluated_us = 0;
};

// external_ids: another start with the same panel id.
struct Restart {
    std::string participant_id;
};

// participants: a new cookie (the panel submission resumed in a new browser).
struct TokenChange {
    std::string participant_id;
    std::string token_digest;
};

// Each writes its row (an INSERT, or the UPDATE its comment names).
void write(SQLite::Database& db, const NewParticipant& row);
void write(SQLite::Database& db, const Progress& row);
void write(SQLite::Database& db, const Assignment& row);
void write(SQLite::Database& db, const Restart& row);
void write(SQLite::Database& db, const TokenChange& row);
void write(SQLite::Database& db, const PhaseResult& row);
void write(SQLite::Database& db, const Event& row);
void write(SQLite::Database& db, const Pastes& row);
void write(SQLite::Database& db, const Bonuses& row);

// Queues `row`'s write in `writes`.
template <class Row> void add(Writes& writes, Row row)
{
    writes.push_back([row = std::move(row)](SQLite::Database& db) { write(db, row); });
}

// Who to read: the participants in progress (start-up), or the one a
// request names (loaded on demand).
struct Lookup {
    std::string token_digest; // empty: not by token
    std::string source;       // with external_id: by panel id
    std::string external_id;
};

// Participants of `study` as the engine holds them (flows not yet
// resolved), with their accepted phases and stored results: every active one
// (start-up), or those `lookup` names.
[[nodiscard]] std::vector<std::shared_ptr<Participant>> read_active(SQLite::Database& db, const std::string& study);
[[nodiscard]] std::vector<std::shared_ptr<Participant>> read_named(SQLite::Database& db, const std::string& study,
                                                                  const Lookup& lookup);

// Completed and active participants per cell (what balancing counts).
[[nodiscard]] std::vector<int> read_cell_fill(SQLite::Database& db, const std::string& study, std::size_t cells);

// Rows whose participants.token still holds a cookie itself (databases from
// before digests), with the digest to store instead.
[[nodiscard]] std::vector<TokenChange> tokens_to_digest(SQLite::Database& db);

} // namespace clicker::flow::rows
