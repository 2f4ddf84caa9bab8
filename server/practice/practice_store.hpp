#pragma once
// The rows of practice phases (migrations/0006_practice.sql): one per move,
// one per answer. Inserts run inside Writer jobs; loads rebuild a phase that
// is not in memory (after a restart) and also run on the writer thread, so no
// I/O thread touches the disk.

#include <cstdint>
#include <string>
#include <vector>

namespace SQLite {
class Database;
}

namespace clicker::practice {

// The participant's phase attempt a row belongs to.
struct PracticeKey {
    std::string participant_id;
    int phase_index = 0;
    int attempt = 0;
};

struct Cells {
    int agent_x = 0, agent_y = 0, box_x = 0, box_y = 0;
};

struct MoveRow {
    std::int64_t client_seq = 0;
    int episode = 0;
    Cells before;
    std::string action;
    Cells after;
    std::string result;
    int wins = 0;
    int losses = 0;
    std::string input;
    double client_time_ms = 0;
    std::int64_t received_us = 0;
};

struct AnswerRow {
    std::int64_t client_seq = 0;
    std::string method;
    std::size_t position = 0;
    std::size_t cycle = 0;
    Cells state;
    std::string action;
    std::string optimal_actions;
    std::string answer;
    bool correct = false;
    int streak = 0;
    std::string input;
    double client_time_ms = 0;
    std::int64_t received_us = 0;
};

void insert_move(SQLite::Database& db, const PracticeKey& key, const MoveRow& row);
void insert_answer(SQLite::Database& db, const PracticeKey& key, const AnswerRow& row);

// In client_seq order.
[[nodiscard]] std::vector<MoveRow> load_moves(SQLite::Database& db, const PracticeKey& key);
[[nodiscard]] std::vector<AnswerRow> load_answers(SQLite::Database& db, const PracticeKey& key);

} // namespace clicker::practice
