#pragma once
// A migrated in-memory database with hand-written participants, for the
// withdrawal tests: each participant has a panel id, a consent, a phase
// result, an event, a training session with two steps and a press.

#include "server/storage/migrations.hpp"
#include "support/rows_mentioning.hpp"

#include <SQLiteCpp/Database.h>
#include <SQLiteCpp/Statement.h>

#include <cstdint>
#include <memory>
#include <string>

namespace clicker::testing {

inline std::unique_ptr<SQLite::Database> withdrawal_db()
{
    auto db = std::make_unique<SQLite::Database>(":memory:", SQLite::OPEN_READWRITE | SQLite::OPEN_CREATE);
    db->exec("PRAGMA foreign_keys = ON");
    storage::apply_migrations(*db, storage::embedded_migrations());
    return db;
}

inline void add_withdrawal_participant(SQLite::Database& db, const std::string& id, const std::string& study,
                                       const std::string& status, const std::string& panel_id,
                                       std::int64_t created_us = 1000)
{
    const auto run = [&db](const std::string& sql) { db.exec(sql); };
    const std::string q = "'" + id + "'";
    run("INSERT INTO participants (participant_id, token, study, source, seed, status, cell, created_us, "
        "last_active_us) VALUES (" + q + ", 'tok-" + id + "', '" + study + "', 'prolific', 7, '" + status + "', 0, " +
        std::to_string(created_us) + ", " + std::to_string(created_us) + ")");
    run("INSERT INTO external_ids (study, source, external_id, participant_id) VALUES ('" + study + "', 'prolific', '" +
        panel_id + "', " + q + ")");
    run("INSERT INTO consents (participant_id, version, agreed, answered_us) VALUES (" + q + ", 'v1', 1, 2000)");
    run("INSERT INTO phase_results (participant_id, phase_index, attempt, phase_id, phase_type, outcome, result, "
        "submitted_us) VALUES (" + q + ", 0, 0, 'consent', 'consent', 'next', '{}', 2000)");
    run("INSERT INTO flow_events (participant_id, at_us, event, phase_index, detail) VALUES (" + q +
        ", 2000, 'phase', 0, '{}')");
    const std::string s = "'s-" + id + "'";
    run("INSERT INTO training_sessions (session_id, participant_id, phase_index, attempt, phase_type, block, seed, "
        "protocol_version, created_us) VALUES (" + s + ", " + q + ", 1, 0, 'training', '{}', 3, 1, 3000)");
    for (int i = 0; i < 2; ++i) {
        run("INSERT INTO training_steps (session_id, step_index, state_before, action, state_after, entropy, "
            "num_applicable, top_probabilities, interval_ms, scheduled_us, sent_us, closed_us, credited_value) VALUES (" +
            s + ", " + std::to_string(i) + ", 'a', 'north', 'b', 0.5, 4, '[]', 1000, 1, 2, 3, 0)");
    }
    run("INSERT INTO training_feedback (session_id, client_seq, shown_step, credited_step, value, input, "
        "client_time_ms, received_us) VALUES (" + s + ", 1, 0, 0, 1, 'key', 10.0, 4000)");
}

} // namespace clicker::testing
