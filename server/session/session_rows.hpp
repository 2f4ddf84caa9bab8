#pragma once
// The rows a training session writes (migrations/0003_training.sql and its
// successors), one struct per table, and the SQL that writes or reads them.
// The session builds a row and hands it to the writer; only this file knows
// the columns. Every function runs inside a Writer job, on the writer thread.

#include "server/flow/training_gateway.hpp"
#include "server/session/feedback_window.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace SQLite {
class Database;
}

namespace clicker::session::rows {

// training_sessions, when the block starts.
struct NewSession {
    std::string session_id;
    flow::TrainingAssignment assignment;
    std::string block; // the block as it runs (JSON text)
    std::uint64_t seed = 0;
    std::int64_t created_us = 0;
};

// training_sessions, when the block ends.
struct SessionEnd {
    std::string session_id;
    std::int64_t ended_us = 0;
    std::string stop_reason;
    bool passed = false;
    std::string summary; // JSON text
};

// training_steps: one per closed step window.
struct Step {
    std::string session_id;
    std::int64_t index = 0;
    std::string state_before;
    std::string action;
    std::string state_after;       // JSON text
    double entropy = 0;            // normalised H, stored clamped to [0, 1]
    std::int64_t num_applicable = 0;
    std::string top_probabilities; // JSON text
    double interval_ms = 0;
    std::int64_t scheduled_us = 0;
    std::int64_t sent_us = 0;
    std::int64_t closed_us = 0;
    std::int64_t paused_us = 0;
    int credited = 0;
    std::string beliefs;           // JSON text; empty: the learner has none
    std::optional<bool> optimal;
};

// training_feedback: a reward or punishment press.
struct Feedback {
    std::string session_id;
    Press press;
    std::int64_t credited_step = 0;
    std::optional<bool> correct;
};

// training_suggestions: an action suggestion.
struct Suggestion {
    std::string session_id;
    std::int64_t client_seq = 0;
    std::int64_t shown_step = 0;
    std::int64_t credited_step = 0;
    std::string action;
    bool matched = false;
    std::optional<bool> correct;
    std::string input;
    double client_time_ms = 0;
    std::int64_t received_us = 0;
};

// training_inputs_after_end: a press or suggestion that came after the block
// stopped taking input.
struct LateInput {
    std::string session_id;
    std::int64_t client_seq = 0;
    std::int64_t shown_step = 0;
    std::optional<int> value;          // feedback
    std::optional<std::string> action; // suggestion
    std::string input;
    double client_time_ms = 0;
    std::int64_t received_us = 0;
};

// training_renders: the frame in which the page drew a step.
struct Render {
    std::string session_id;
    std::int64_t step_index = 0;
    double frame_time_ms = 0;
    double drawn_ms = 0;
    std::int64_t received_us = 0;
};

// training_clock_samples: one ping's round trip.
struct ClockSample {
    std::string session_id;
    std::int64_t ping_id = 0;
    std::int64_t sent_us = 0;
    double client_time_ms = 0;
    std::int64_t received_us = 0;
    std::int64_t rtt_us = 0;
    double offset_ms = 0;
};

// training_pauses: a span in which the open window's clock stood still.
struct Pause {
    std::string session_id;
    std::int64_t started_us = 0;
    std::int64_t ended_us = 0;
    std::string reason;
    std::int64_t step_index = 0;
};

void insert(SQLite::Database& db, const NewSession& row);
void update(SQLite::Database& db, const SessionEnd& row);
void insert(SQLite::Database& db, const Step& row);
void insert(SQLite::Database& db, const Feedback& row);
void insert(SQLite::Database& db, const Suggestion& row);
void insert(SQLite::Database& db, const LateInput& row);
void insert(SQLite::Database& db, const Render& row);
void insert(SQLite::Database& db, const ClockSample& row);
void insert(SQLite::Database& db, const Pause& row);

// What a rebuild reads back of a block that ran before (a restart, a reload
// after the session was dropped).
struct StoredStep {
    std::int64_t index = 0;
    std::string action;
    int credited = 0;
    double interval_ms = 0;
};
struct StoredSession {
    bool found = false;
    std::string session_id;
    std::uint64_t seed = 0;
    std::string block;
    bool ended = false;
    std::string stop_reason;
    bool passed = false;
    std::string summary; // JSON, as training_finished reported it
    std::vector<StoredStep> steps;
    std::vector<std::pair<std::int64_t, Press>> feedback;                         // (credited_step, press)
    std::vector<std::tuple<std::int64_t, std::int64_t, std::string>> suggestions; // (credited_step, seq, action)
};

[[nodiscard]] StoredSession read_session(SQLite::Database& db, const flow::TrainingAssignment& assignment);

} // namespace clicker::session::rows
