// The dashboard's own aggregations on a hand-built database: Loftin's
// strategy switches, Raza's Table 2 counts and the Likert distributions.
// Every expected number is worked out in the comments.
#include "server/researcher/plot_data.hpp"
#include "server/storage/database.hpp"

#include "support/temp_dir.hpp"

#include <SQLiteCpp/Database.h>
#include <SQLiteCpp/Statement.h>

#include <gtest/gtest.h>

using namespace clicker;
using nlohmann::json;

namespace {

void run(SQLite::Database& db, const std::string& sql) { db.exec(sql); }

std::unique_ptr<SQLite::Database> plot_fixture_db()
{
    auto db = storage::open_database(clicker::testing::fresh_temp_dir("plots") / "db.sqlite", storage::Access::read_write);
    run(*db, "INSERT INTO participants (participant_id, token, study, source, seed, status, cell, cell_label, "
             "current_phase, created_us, last_active_us) VALUES "
             "('a', 'ta', 's', 'direct', 1, 'completed', 0, 'c1', 0, 1, 1), "
             "('b', 'tb', 's', 'direct', 1, 'completed', 1, 'c2', 0, 1, 1), "
             "('z', 'tz', 'other', 'direct', 1, 'completed', 0, 'c1', 0, 1, 1)");
    run(*db, "INSERT INTO training_sessions (session_id, participant_id, phase_index, attempt, phase_type, block, seed, "
             "protocol_version, created_us) VALUES "
             "('ta', 'a', 2, 0, 'training', '{\"learner\":{\"type\":\"q_sfra\"}}', 1, 1, 1), "
             "('tb', 'b', 2, 0, 'training', '{\"learner\":{\"type\":\"q_sfaa\"}}', 1, 1, 1), "
             "('tt', 'a', 1, 0, 'tutorial', '{\"learner\":{\"type\":\"q_sfra\"}}', 1, 1, 1), "
             "('tz', 'z', 2, 0, 'training', '{\"learner\":{\"type\":\"q_sfra\"}}', 1, 1, 1)");
    // ta, first half (steps 0-3): optimal 1 0 1 0 with feedback +1 -1 +1 -1: every action got feedback,
    // mu+ = 0/2, mu- = 0/2 -> R+/P+. Second half (4-7): optimal 1 0 1 0 with feedback 0 0 0 -1:
    // mu+ = 2/2 -> R-, mu- = 1/2 (not below 0.5) -> P-: R-/P-.
    const int optimal[] = {1, 0, 1, 0, 1, 0, 1, 0};
    const int feedback[] = {1, -1, 1, -1, 0, 0, 0, -1};
    for (int i = 0; i < 8; ++i) {
        SQLite::Statement s(*db, "INSERT INTO training_steps (session_id, step_index, state_before, action, state_after, "
                                 "entropy, num_applicable, top_probabilities, interval_ms, scheduled_us, sent_us, "
                                 "closed_us, credited_value, optimal) VALUES ('ta', ?, '', 'n', '', 0, 4, '[]', 500, 0, "
                                 "0, 0, ?, ?)");
        s.bind(1, i);
        s.bind(2, feedback[i]);
        s.bind(3, optimal[i]);
        s.exec();
    }
    // tb: two steps, the first half holds only a correct action: no class, left out of Table II.
    // tt (a tutorial) and tz (another study) have steps that must not count.
    run(*db, "INSERT INTO training_steps (session_id, step_index, state_before, action, state_after, entropy, "
             "num_applicable, top_probabilities, interval_ms, scheduled_us, sent_us, closed_us, credited_value, optimal) "
             "VALUES ('tb', 0, '', 'n', '', 0, 4, '[]', 500, 0, 0, 0, 0, 1), "
             "('tb', 1, '', 'n', '', 0, 4, '[]', 500, 0, 0, 0, 0, 0), "
             "('tt', 0, '', 'n', '', 0, 4, '[]', 500, 0, 0, 0, 1, 1), "
             "('tz', 0, '', 'n', '', 0, 4, '[]', 500, 0, 0, 0, 1, 1)");
    // ta presses: correct 1 1 0 NULL 1 -> 5 feedbacks, 3 correct, 1 wrong (the unscored one in neither).
    run(*db, "INSERT INTO training_feedback (session_id, client_seq, shown_step, credited_step, value, input, "
             "client_time_ms, received_us, correct) VALUES "
             "('ta', 0, 0, 0, 1, 'key', 0, 0, 1), ('ta', 1, 1, 1, -1, 'key', 0, 0, 1), "
             "('ta', 2, 2, 2, 1, 'key', 0, 0, 0), ('ta', 3, 3, 3, -1, 'key', 0, 0, NULL), "
             "('ta', 4, 7, 7, -1, 'key', 0, 0, 1), ('tt', 0, 0, 0, 1, 'key', 0, 0, 1)");
    // tb suggestions: correct 1 0 0 -> 3 feedbacks, 1 correct, 2 wrong.
    run(*db, "INSERT INTO training_suggestions (session_id, client_seq, shown_step, credited_step, action, matched, "
             "correct, input, client_time_ms, received_us) VALUES "
             "('tb', 0, 0, 0, 'n', 1, 1, 'key', 0, 0), ('tb', 1, 0, 0, 's', 0, 0, 'key', 0, 0), "
             "('tb', 2, 1, 1, 'e', 0, 0, 'key', 0, 0)");
    run(*db, "INSERT INTO survey_responses (participant_id, phase_index, item_id, item_type, value, wording, "
             "attention_check) VALUES "
             "('a', 3, 'q1', 'likert', '\"2\"', 'It learned.', 0), ('b', 3, 'q1', 'likert', '\"2\"', 'It learned.', 0), "
             "('a', 4, 'q9', 'likert', '\"7\"', 'Seven points.', 0), "
             "('a', 3, 'att', 'likert', '\"1\"', 'Pick the first.', 1), ('a', 1, 'age', 'number', '30', 'Age', 0), "
             "('z', 3, 'q1', 'likert', '\"5\"', 'It learned.', 0)");
    return db;
}

} // namespace

TEST(PlotData, StrategySwitchesCountFirstAndSecondHalfClassesPerCondition)
{
    auto db = plot_fixture_db();
    EXPECT_EQ(researcher::strategy_switches(*db, "s"),
              json::parse(R"([{"condition": "c1", "begin": "R+/P+", "end": "R-/P-", "blocks": 1}])"));
}

TEST(PlotData, AssignmentCountsSumTrainingBlocksPerConditionAndMethod)
{
    auto db = plot_fixture_db();
    EXPECT_EQ(researcher::assignment_counts(*db, "s"), json::parse(R"([
        {"condition": "c1", "method": "q_sfra", "steps": 8, "feedback": 5, "correct": 3, "wrong": 1},
        {"condition": "c2", "method": "q_sfaa", "steps": 2, "feedback": 3, "correct": 1, "wrong": 2}])"));
}

TEST(PlotData, LikertCountsPerPointAndConditionWithoutAttentionChecks)
{
    auto db = plot_fixture_db();
    study::Study served;
    served.name = "s";
    served.scales = json::parse(R"({"agree5": ["SD", "D", "N", "A", "SA"]})");
    served.phases = json::parse(R"([{"type": "survey", "items": [
        {"id": "att", "type": "likert", "scale": "agree5"}, {"id": "q1", "type": "likert", "scale": "agree5"}]}])");
    EXPECT_EQ(researcher::likert_distributions(*db, served, "s"), json::parse(R"([
        {"item": "q1", "wording": "It learned.", "points": ["SD", "D", "N", "A", "SA"],
         "counts": {"c1": [0, 1, 0, 0, 0], "c2": [0, 1, 0, 0, 0]}},
        {"item": "q9", "wording": "Seven points.", "points": ["1", "2", "3", "4", "5", "6", "7"],
         "counts": {"c1": [0, 0, 0, 0, 0, 0, 1]}}])"));
}
