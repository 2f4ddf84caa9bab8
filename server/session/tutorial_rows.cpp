#include "server/session/tutorial_rows.hpp"

#include "server/storage/prepared_statement.hpp"

#include <SQLiteCpp/Statement.h>

namespace clicker::session {

void insert_prompt_shown(SQLite::Database& db, const PromptShownRow& row)
{
    // OR IGNORE: a rebuilt session that shows a prompt its first run stored.
    storage::Prepared s(db, "INSERT OR IGNORE INTO training_tutorial_prompts (session_id, prompt_id, shown_step, ask, "
                            "shown_us) VALUES (?,?,?,?,?)");
    s->bind(1, row.session_id);
    s->bind(2, row.prompt_id);
    s->bind(3, row.shown_step);
    s->bind(4, row.ask);
    s->bind(5, row.shown_us);
    s->exec();
}

void update_prompt_ended(SQLite::Database& db, const PromptEndedRow& row)
{
    storage::Prepared s(db, "UPDATE training_tutorial_prompts SET ended_step = ?, outcome = ?, ended_us = ? "
                            "WHERE session_id = ? AND prompt_id = ? AND outcome IS NULL");
    s->bind(1, row.ended_step);
    s->bind(2, row.outcome);
    s->bind(3, row.ended_us);
    s->bind(4, row.session_id);
    s->bind(5, row.prompt_id);
    s->exec();
}

void insert_finish_request(SQLite::Database& db, const FinishRequestRow& row)
{
    storage::Prepared s(db, "INSERT OR IGNORE INTO training_finish_requests (session_id, client_seq, shown_step, "
                            "steps_shown, active_ms, accepted, client_time_ms, received_us) VALUES (?,?,?,?,?,?,?,?)");
    s->bind(1, row.session_id);
    s->bind(2, row.client_seq);
    s->bind(3, row.shown_step);
    s->bind(4, row.steps_shown);
    s->bind(5, row.active_ms);
    s->bind(6, row.accepted ? 1 : 0);
    s->bind(7, row.client_time_ms);
    s->bind(8, row.received_us);
    s->exec();
}

std::set<std::int64_t> finish_request_seqs(SQLite::Database& db, const std::string& session_id)
{
    std::set<std::int64_t> seqs;
    SQLite::Statement s(db, "SELECT client_seq FROM training_finish_requests WHERE session_id = ?");
    s.bind(1, session_id);
    while (s.executeStep()) {
        seqs.insert(s.getColumn(0).getInt64());
    }
    return seqs;
}

} // namespace clicker::session
