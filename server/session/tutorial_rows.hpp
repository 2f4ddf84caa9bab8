#pragma once
// The rows of a tutorial's prompts and of "Finish training" presses
// (migration 0009): plain values and the statements that write them, run
// as writer jobs by the training session.

#include <SQLiteCpp/Database.h>

#include <cstdint>
#include <set>
#include <string>

namespace clicker::session {

struct PromptShownRow {
    std::string session_id;
    std::string prompt_id;
    std::int64_t shown_step = 0;
    std::string ask;
    std::int64_t shown_us = 0;
};

struct PromptEndedRow {
    std::string session_id;
    std::string prompt_id;
    std::int64_t ended_step = 0;
    std::string outcome;
    std::int64_t ended_us = 0;
};

struct FinishRequestRow {
    std::string session_id;
    std::int64_t client_seq = 0;
    std::int64_t shown_step = 0;
    std::int64_t steps_shown = 0;
    double active_ms = 0.0;
    bool accepted = false;
    double client_time_ms = 0.0;
    std::int64_t received_us = 0;
};

void insert_prompt_shown(SQLite::Database& db, const PromptShownRow& row);
void update_prompt_ended(SQLite::Database& db, const PromptEndedRow& row);
void insert_finish_request(SQLite::Database& db, const FinishRequestRow& row);
// The client seqs of a session's stored finish presses (a rebuild never
// lets the page reuse them).
[[nodiscard]] std::set<std::int64_t> finish_request_seqs(SQLite::Database& db, const std::string& session_id);

} // namespace clicker::session
