// 200 simulated participants through studies/action-assignment (Raza et
// al.'s Sokoban; SfRA then SfAA or the reverse, balanced): every participant
// completes, the two orders fill evenly, the practice phases are passed as
// their rules say (two wins and two losses; seven right answers in a row,
// each practice of the method trained next), every training block runs its
// 200 steps with presses (SfRA) or suggestions (SfAA) scored against the
// optimal moves, the simulated trainers (the study's simulation.json) give
// Raza et al.'s Table 2 feedback rates and correctness within 10 points with
// SfAA at least 4 points more correct than SfRA (H1), Q1-Q7 are answered,
// and `clicker export` writes every row it stores.
#include "server/simulate/learner_table.hpp"
#include "support/query_int.hpp"
#include "server/simulate/simulation.hpp"
#include "support/temp_dir.hpp"
#include "simulate_test_support.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <map>

using namespace clicker;
using clicker::testing::query_int;

TEST(ActionAssignmentSimulation, TwoHundredParticipantsLeaveEveryRowAndExportCompletely)
{
    const auto dir = clicker::testing::fresh_temp_dir("aa200");
    auto c = clicker::testing::shipped_study("action-assignment", dir / "study.sqlite", 200, 31); // practice error 0.1
    const auto result = simulate::run_simulation(c);
    ASSERT_TRUE(result.problems.empty()) << result.problems.front();
    EXPECT_EQ(result.protocol_errors, 0) << result.first_protocol_error;
    ASSERT_EQ(result.statuses.size(), 1u);
    EXPECT_EQ(result.statuses.at("completed"), 200);
    ASSERT_EQ(result.cell_fill.size(), 2u); // condition 1: SfRA first; condition 2: SfAA first
    EXPECT_LE(std::abs(result.cell_fill[0] - result.cell_fill[1]), 1);
    EXPECT_EQ(result.cell_fill[0] + result.cell_fill[1], 200);

    SQLite::Database db(c.db_file.string(), SQLite::OPEN_READONLY);
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM participants WHERE status = 'completed' AND study = 'action-assignment'"), 200);
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM consents WHERE agreed = 1"), 200);
    // 12 phases submitted: consent, instructions, 2 x (practice, intro, training, done/survey), two more pages.
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM phase_results"), 200 * 12);
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM phase_results WHERE phase_type IN ('practice_control', 'practice_feedback') "
                        "AND json_extract(result, '$.stop_reason') = 'passed'"),
              200 * 3);

    // Direct control: exactly two wins and two losses each, all moves stored.
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM (SELECT participant_id FROM practice_moves GROUP BY participant_id "
                        "HAVING SUM(result = 'win') = 2 AND SUM(result = 'loss') = 2)"),
              200);
    // Feedback practice: each of the two ends at the seventh right answer in a row.
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM (SELECT participant_id, phase_index FROM practice_answers "
                        "GROUP BY participant_id, phase_index HAVING MAX(streak) = 7 AND "
                        "SUM(streak = 7) = 1)"),
              200 * 2);
    EXPECT_NEAR(db.execAndGet("SELECT AVG(correct) FROM practice_answers").getDouble(), 0.9, 0.03);
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM practice_moves") + query_int(db, "SELECT COUNT(*) FROM practice_answers"),
              result.practice_inputs);
    // Each practice is of the method the next training block uses.
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM (SELECT a.participant_id, a.phase_index FROM practice_answers a "
                        "JOIN training_sessions s ON s.participant_id = a.participant_id AND s.phase_index = a.phase_index + 2 "
                        "WHERE json_extract(s.block, '$.learner.type') = 'q_' || a.method "
                        "GROUP BY a.participant_id, a.phase_index)"),
              200 * 2);

    // Two blocks of 200 steps each, one per method.
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM (SELECT participant_id FROM training_sessions GROUP BY participant_id "
                        "HAVING SUM(json_extract(block, '$.learner.type') = 'q_sfra') = 1 AND "
                        "SUM(json_extract(block, '$.learner.type') = 'q_sfaa') = 1)"),
              200);
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM training_sessions WHERE stop_reason = 'step_limit' AND "
                        "json_extract(summary, '$.steps') = 200"),
              200 * 2);
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM training_steps"), 200 * 2 * 200);
    EXPECT_EQ(result.steps, 200 * 2 * 200);
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM training_renders"), result.steps);
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM training_feedback"), result.presses);
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM training_suggestions"), result.suggestions);
    // Only the exit steps are unscored (the paper leaves them out).
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM training_steps WHERE optimal IS NULL"),
              query_int(db, "SELECT COUNT(*) FROM training_steps WHERE action = 'exit'"));
    // Presses only in SfRA blocks, suggestions only in SfAA blocks.
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM training_feedback f JOIN training_sessions s USING (session_id) "
                        "WHERE json_extract(s.block, '$.learner.type') <> 'q_sfra'"),
              0);
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM training_suggestions g JOIN training_sessions s USING (session_id) "
                        "WHERE json_extract(s.block, '$.learner.type') <> 'q_sfaa'"),
              0);
    // SfRA: exit steps get no press.
    EXPECT_GT(result.presses, 200 * 200 / 2);
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM training_feedback f JOIN training_steps t ON t.session_id = f.session_id "
                        "AND t.step_index = f.shown_step WHERE t.action = 'exit'"),
              0);
    // Raza et al. Table 2 and H1, measured as blocks.csv measures them (a late
    // suggestion, past its window, is scored in the state then on screen).
    clicker::testing::expect_paper_statistics(c, "action-assignment");

    // Q1-Q7 and the two attention checks: everything but the optional Q7 answered.
    EXPECT_EQ(query_int(db, "SELECT COUNT(DISTINCT participant_id) FROM survey_responses"), 200);
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM survey_responses WHERE item_id <> 'q7_comments' AND value IS NOT NULL"),
              200 * 8);
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM survey_responses WHERE attention_check = 1 AND attention_pass = 1"), 200 * 2);

    // --table's per-learner rows: SfAA and SfRA, 200 blocks of 200 steps each, with the Sokoban columns.
    const auto table = simulate::learner_table(c.db_file);
    ASSERT_EQ(table.size(), 2u);
    EXPECT_EQ(table[0].learner, "q_sfaa");
    EXPECT_EQ(table[1].learner, "q_sfra");
    for (const auto& row : table) {
        EXPECT_EQ(row.blocks, 200) << row.learner;
        EXPECT_DOUBLE_EQ(row.mean_steps, 200.0) << row.learner;
        ASSERT_TRUE(row.mean_wins && row.mean_losses && row.correct_share) << row.learner;
        EXPECT_FALSE(row.mean_accuracy) << row.learner;
        EXPECT_GT(*row.correct_share, 0.7) << row.learner;
    }
    EXPECT_GT(*table[0].correct_share, *table[1].correct_share); // SfAA more correct than SfRA (H1)

    std::map<std::string, int> analysis;
    clicker::testing::expect_complete_export(c.db_file, dir,
                                             {"participants", "consents", "phase_results", "survey_responses",
                                              "practice_moves", "practice_answers", "training_sessions",
                                              "training_steps", "training_feedback", "training_suggestions",
                                              "training_renders", "training_clock_samples"},
                                             analysis);
    EXPECT_EQ(analysis["steps.csv"], result.steps);
    EXPECT_EQ(analysis["blocks.csv"], 200 * 2);
    EXPECT_EQ(analysis["participants.csv"], 200);
}
