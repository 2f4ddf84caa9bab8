#include "server/session/session_rows.hpp"

#include "server/protocol/server_message.hpp"
#include "server/storage/prepared_statement.hpp"

#include <SQLiteCpp/Database.h>
#include <SQLiteCpp/Statement.h>

#include <algorithm>

namespace clicker::session::rows {

namespace {

void bind_optional(SQLite::Statement& s, int i, const std::optional<bool>& v)
{
    if (v) {
        s.bind(i, *v ? 1 : 0);
    } else {
        s.bind(i);
    }
}

} // namespace

void insert(SQLite::Database& db, const NewSession& row)
{
    SQLite::Statement s(db, "INSERT INTO training_sessions (session_id, participant_id, phase_index, attempt, "
                            "phase_type, block, seed, protocol_version, created_us) VALUES (?,?,?,?,?,?,?,?,?)");
    s.bind(1, row.session_id);
    s.bind(2, row.assignment.participant_id);
    s.bind(3, row.assignment.phase_index);
    s.bind(4, row.assignment.attempt);
    s.bind(5, row.assignment.phase_type);
    s.bind(6, row.block);
    s.bind(7, static_cast<std::int64_t>(row.seed));
    s.bind(8, protocol::version);
    s.bind(9, row.created_us);
    s.exec();
}

void update(SQLite::Database& db, const SessionEnd& row)
{
    SQLite::Statement s(db, "UPDATE training_sessions SET ended_us = ?, stop_reason = ?, passed = ?, summary = ? "
                            "WHERE session_id = ?");
    s.bind(1, row.ended_us);
    s.bind(2, row.stop_reason);
    s.bind(3, row.passed ? 1 : 0);
    s.bind(4, row.summary);
    s.bind(5, row.session_id);
    s.exec();
}

void insert(SQLite::Database& db, const Step& row)
{
    storage::Prepared s(db, "INSERT INTO training_steps (session_id, step_index, state_before, action, state_after, "
                            "entropy, num_applicable, top_probabilities, interval_ms, scheduled_us, sent_us, "
                            "closed_us, paused_us, credited_value, beliefs, optimal) "
                            "VALUES (?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?)");
    s->bind(1, row.session_id);
    s->bind(2, row.index);
    s->bind(3, row.state_before);
    s->bind(4, row.action);
    s->bind(5, row.state_after);
    s->bind(6, std::clamp(row.entropy, 0.0, 1.0));
    s->bind(7, row.num_applicable);
    s->bind(8, row.top_probabilities);
    s->bind(9, row.interval_ms);
    s->bind(10, row.scheduled_us);
    s->bind(11, row.sent_us);
    s->bind(12, row.closed_us);
    s->bind(13, row.paused_us);
    s->bind(14, row.credited);
    if (row.beliefs.empty()) {
        s->bind(15);
    } else {
        s->bind(15, row.beliefs);
    }
    bind_optional(*s, 16, row.optimal);
    s->exec();
}

void insert(SQLite::Database& db, const Feedback& row)
{
    // OR IGNORE: a press resent after a restart is stored once.
    storage::Prepared s(db, "INSERT OR IGNORE INTO training_feedback (session_id, client_seq, shown_step, "
                            "credited_step, value, input, client_time_ms, received_us, correct) "
                            "VALUES (?,?,?,?,?,?,?,?,?)");
    s->bind(1, row.session_id);
    s->bind(2, row.press.seq);
    s->bind(3, row.press.shown_step);
    s->bind(4, row.credited_step);
    s->bind(5, row.press.value);
    s->bind(6, std::string(protocol::to_string(row.press.input)));
    s->bind(7, row.press.client_time_ms);
    s->bind(8, row.press.received_us);
    bind_optional(*s, 9, row.correct);
    s->exec();
}

void insert(SQLite::Database& db, const Suggestion& row)
{
    storage::Prepared s(db, "INSERT OR IGNORE INTO training_suggestions (session_id, client_seq, shown_step, "
                            "credited_step, action, matched, correct, input, client_time_ms, received_us) "
                            "VALUES (?,?,?,?,?,?,?,?,?,?)");
    s->bind(1, row.session_id);
    s->bind(2, row.client_seq);
    s->bind(3, row.shown_step);
    s->bind(4, row.credited_step);
    s->bind(5, row.action);
    s->bind(6, row.matched ? 1 : 0);
    bind_optional(*s, 7, row.correct);
    s->bind(8, row.input);
    s->bind(9, row.client_time_ms);
    s->bind(10, row.received_us);
    s->exec();
}

void insert(SQLite::Database& db, const LateInput& row)
{
    // OR IGNORE: a resend after a restart (the session does not rebuild the
    // sequence numbers of these).
    storage::Prepared s(db, "INSERT OR IGNORE INTO training_inputs_after_end (session_id, client_seq, kind, "
                            "shown_step, value, action, input, client_time_ms, received_us) "
                            "VALUES (?,?,?,?,?,?,?,?,?)");
    s->bind(1, row.session_id);
    s->bind(2, row.client_seq);
    s->bind(3, row.value ? "feedback" : "suggestion");
    s->bind(4, row.shown_step);
    if (row.value) {
        s->bind(5, *row.value);
        s->bind(6);
    } else {
        s->bind(5);
        s->bind(6, row.action.value_or(""));
    }
    s->bind(7, row.input);
    s->bind(8, row.client_time_ms);
    s->bind(9, row.received_us);
    s->exec();
}

void insert(SQLite::Database& db, const Render& row)
{
    storage::Prepared s(db, "INSERT OR IGNORE INTO training_renders (session_id, step_index, frame_time_ms, "
                            "drawn_ms, received_us) VALUES (?,?,?,?,?)");
    s->bind(1, row.session_id);
    s->bind(2, row.step_index);
    s->bind(3, row.frame_time_ms);
    s->bind(4, row.drawn_ms);
    s->bind(5, row.received_us);
    s->exec();
}

void insert(SQLite::Database& db, const ClockSample& row)
{
    storage::Prepared s(db, "INSERT OR IGNORE INTO training_clock_samples (session_id, ping_id, sent_us, "
                            "client_time_ms, received_us, rtt_us, offset_ms) VALUES (?,?,?,?,?,?,?)");
    s->bind(1, row.session_id);
    s->bind(2, row.ping_id);
    s->bind(3, row.sent_us);
    s->bind(4, row.client_time_ms);
    s->bind(5, row.received_us);
    s->bind(6, row.rtt_us);
    s->bind(7, row.offset_ms);
    s->exec();
}

void insert(SQLite::Database& db, const Pause& row)
{
    SQLite::Statement s(db, "INSERT OR IGNORE INTO training_pauses (session_id, started_us, ended_us, duration_us, "
                            "reason, step_index) VALUES (?,?,?,?,?,?)");
    s.bind(1, row.session_id);
    s.bind(2, row.started_us);
    s.bind(3, row.ended_us);
    s.bind(4, row.ended_us - row.started_us);
    s.bind(5, row.reason);
    s.bind(6, row.step_index);
    s.exec();
}

StoredSession read_session(SQLite::Database& db, const flow::TrainingAssignment& a)
{
    StoredSession stored;
    SQLite::Statement s(db, "SELECT session_id, seed, block, ended_us IS NOT NULL, coalesce(stop_reason, ''), "
                            "coalesce(passed, 0), coalesce(summary, '') FROM training_sessions WHERE participant_id = ? AND "
                            "phase_index = ? AND attempt = ?");
    s.bind(1, a.participant_id);
    s.bind(2, a.phase_index);
    s.bind(3, a.attempt);
    if (!s.executeStep()) {
        return stored;
    }
    stored.found = true;
    stored.session_id = s.getColumn(0).getString();
    stored.seed = static_cast<std::uint64_t>(s.getColumn(1).getInt64());
    stored.block = s.getColumn(2).getString();
    stored.ended = s.getColumn(3).getInt() != 0;
    stored.stop_reason = s.getColumn(4).getString();
    stored.passed = s.getColumn(5).getInt() != 0;
    stored.summary = s.getColumn(6).getString();
    SQLite::Statement steps(db, "SELECT step_index, action, credited_value, interval_ms FROM training_steps "
                                "WHERE session_id = ? ORDER BY step_index");
    steps.bind(1, stored.session_id);
    while (steps.executeStep()) {
        stored.steps.push_back({steps.getColumn(0).getInt64(), steps.getColumn(1).getString(),
                                steps.getColumn(2).getInt(), steps.getColumn(3).getDouble()});
    }
    SQLite::Statement fb(db, "SELECT client_seq, shown_step, credited_step, value, input, client_time_ms, "
                             "received_us FROM training_feedback WHERE session_id = ? ORDER BY received_us, "
                             "client_seq");
    fb.bind(1, stored.session_id);
    while (fb.executeStep()) {
        Press p;
        p.seq = fb.getColumn(0).getInt64();
        p.shown_step = fb.getColumn(1).getInt64();
        p.value = fb.getColumn(3).getInt();
        p.input = fb.getColumn(4).getString() == "key" ? protocol::InputDevice::key : protocol::InputDevice::button;
        p.client_time_ms = fb.getColumn(5).getDouble();
        p.received_us = fb.getColumn(6).getInt64();
        stored.feedback.emplace_back(fb.getColumn(2).getInt64(), p);
    }
    SQLite::Statement sg(db, "SELECT credited_step, client_seq, action FROM training_suggestions WHERE "
                             "session_id = ? ORDER BY received_us, client_seq");
    sg.bind(1, stored.session_id);
    while (sg.executeStep()) {
        stored.suggestions.emplace_back(sg.getColumn(0).getInt64(), sg.getColumn(1).getInt64(),
                                        sg.getColumn(2).getString());
    }
    return stored;
}

} // namespace clicker::session::rows
