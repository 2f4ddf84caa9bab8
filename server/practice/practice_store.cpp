#include "server/practice/practice_store.hpp"

#include <SQLiteCpp/Database.h>
#include <SQLiteCpp/Statement.h>

namespace clicker::practice {

namespace {

void bind_key(SQLite::Statement& st, const PracticeKey& key)
{
    st.bind(1, key.participant_id);
    st.bind(2, key.phase_index);
    st.bind(3, key.attempt);
}

int bind_cells(SQLite::Statement& st, int at, const Cells& c)
{
    st.bind(at, c.agent_x);
    st.bind(at + 1, c.agent_y);
    st.bind(at + 2, c.box_x);
    st.bind(at + 3, c.box_y);
    return at + 4;
}

Cells cells_at(SQLite::Statement& q, int at)
{
    return {q.getColumn(at).getInt(), q.getColumn(at + 1).getInt(), q.getColumn(at + 2).getInt(),
            q.getColumn(at + 3).getInt()};
}

} // namespace

void insert_move(SQLite::Database& db, const PracticeKey& key, const MoveRow& row)
{
    SQLite::Statement st(db, "INSERT INTO practice_moves (participant_id, phase_index, attempt, client_seq, episode, "
                             "agent_x, agent_y, box_x, box_y, action, next_agent_x, next_agent_y, next_box_x, "
                             "next_box_y, result, wins, losses, input, client_time_ms, received_us) "
                             "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
    bind_key(st, key);
    st.bind(4, static_cast<std::int64_t>(row.client_seq));
    st.bind(5, row.episode);
    int at = bind_cells(st, 6, row.before);
    st.bind(at++, row.action);
    at = bind_cells(st, at, row.after);
    st.bind(at++, row.result);
    st.bind(at++, row.wins);
    st.bind(at++, row.losses);
    st.bind(at++, row.input);
    st.bind(at++, row.client_time_ms);
    st.bind(at, static_cast<std::int64_t>(row.received_us));
    st.exec();
}

void insert_answer(SQLite::Database& db, const PracticeKey& key, const AnswerRow& row)
{
    SQLite::Statement st(db, "INSERT INTO practice_answers (participant_id, phase_index, attempt, client_seq, method, "
                             "position, cycle, agent_x, agent_y, box_x, box_y, action, optimal_actions, answer, "
                             "correct, streak, input, client_time_ms, received_us) "
                             "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
    bind_key(st, key);
    st.bind(4, static_cast<std::int64_t>(row.client_seq));
    st.bind(5, row.method);
    st.bind(6, static_cast<std::int64_t>(row.position));
    st.bind(7, static_cast<std::int64_t>(row.cycle));
    int at = bind_cells(st, 8, row.state);
    st.bind(at++, row.action);
    st.bind(at++, row.optimal_actions);
    st.bind(at++, row.answer);
    st.bind(at++, row.correct ? 1 : 0);
    st.bind(at++, row.streak);
    st.bind(at++, row.input);
    st.bind(at++, row.client_time_ms);
    st.bind(at, static_cast<std::int64_t>(row.received_us));
    st.exec();
}

std::vector<MoveRow> load_moves(SQLite::Database& db, const PracticeKey& key)
{
    SQLite::Statement q(db, "SELECT client_seq, episode, agent_x, agent_y, box_x, box_y, action, next_agent_x, "
                            "next_agent_y, next_box_x, next_box_y, result, wins, losses, input, client_time_ms, "
                            "received_us FROM practice_moves WHERE participant_id = ? AND phase_index = ? AND "
                            "attempt = ? ORDER BY client_seq");
    bind_key(q, key);
    std::vector<MoveRow> rows;
    while (q.executeStep()) {
        MoveRow r;
        r.client_seq = q.getColumn(0).getInt64();
        r.episode = q.getColumn(1).getInt();
        r.before = cells_at(q, 2);
        r.action = q.getColumn(6).getString();
        r.after = cells_at(q, 7);
        r.result = q.getColumn(11).getString();
        r.wins = q.getColumn(12).getInt();
        r.losses = q.getColumn(13).getInt();
        r.input = q.getColumn(14).getString();
        r.client_time_ms = q.getColumn(15).getDouble();
        r.received_us = q.getColumn(16).getInt64();
        rows.push_back(std::move(r));
    }
    return rows;
}

std::vector<AnswerRow> load_answers(SQLite::Database& db, const PracticeKey& key)
{
    SQLite::Statement q(db, "SELECT client_seq, method, position, cycle, agent_x, agent_y, box_x, box_y, action, "
                            "optimal_actions, answer, correct, streak, input, client_time_ms, received_us "
                            "FROM practice_answers WHERE participant_id = ? AND phase_index = ? AND attempt = ? "
                            "ORDER BY client_seq");
    bind_key(q, key);
    std::vector<AnswerRow> rows;
    while (q.executeStep()) {
        AnswerRow r;
        r.client_seq = q.getColumn(0).getInt64();
        r.method = q.getColumn(1).getString();
        r.position = static_cast<std::size_t>(q.getColumn(2).getInt64());
        r.cycle = static_cast<std::size_t>(q.getColumn(3).getInt64());
        r.state = cells_at(q, 4);
        r.action = q.getColumn(8).getString();
        r.optimal_actions = q.getColumn(9).getString();
        r.answer = q.getColumn(10).getString();
        r.correct = q.getColumn(11).getInt() != 0;
        r.streak = q.getColumn(12).getInt();
        r.input = q.getColumn(13).getString();
        r.client_time_ms = q.getColumn(14).getDouble();
        r.received_us = q.getColumn(15).getInt64();
        rows.push_back(std::move(r));
    }
    return rows;
}

} // namespace clicker::practice
