// 200 simulated participants through studies/learning-from-nothing (the
// chase task; SABL, I-SABL, M-0 and M+0 in a balanced Latin square): every
// participant completes, the four orders fill evenly, every row a
// participant leaves is there (consent, survey answers, strategy prompts,
// four training sessions with steps, renders and scored presses, the bonus
// rule's verdict), the simulated trainers (the study's simulation.json:
// Loftin et al.'s Table I shares, epsilon 0.085, Table II switches) show the
// paper's strategy shares within 10 points and its trainer error within
// 0.03, stop by their rule, and `clicker export` writes every row it stores.
#include "server/simulate/learner_table.hpp"
#include "support/query_int.hpp"
#include "server/simulate/simulation.hpp"
#include "support/temp_dir.hpp"
#include "simulate_test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <numeric>

using namespace clicker;
using clicker::testing::query_int;

TEST(LearningFromNothingSimulation, TwoHundredParticipantsLeaveEveryRowAndExportCompletely)
{
    const auto dir = clicker::testing::fresh_temp_dir("lfn200");
    // The study's trainers: everyone understood the tutorial (verification_pass 1),
    // so the finish rule's run of right actions is a run of optimal steps.
    auto c = clicker::testing::shipped_study("learning-from-nothing", dir / "study.sqlite", 200, 21);
    const auto result = simulate::run_simulation(c);
    ASSERT_TRUE(result.problems.empty()) << result.problems.front();
    EXPECT_EQ(result.protocol_errors, 0) << result.first_protocol_error;
    ASSERT_EQ(result.statuses.size(), 1u);
    EXPECT_EQ(result.statuses.at("completed"), 200);
    ASSERT_EQ(result.cell_fill.size(), 4u); // the four rows of the Latin square
    const auto [lo, hi] = std::minmax_element(result.cell_fill.begin(), result.cell_fill.end());
    EXPECT_LE(*hi - *lo, 1);
    EXPECT_EQ(std::accumulate(result.cell_fill.begin(), result.cell_fill.end(), 0), 200);
    EXPECT_EQ(result.suggestions, 0);
    EXPECT_EQ(result.practice_inputs, 0);

    SQLite::Database db(c.db_file.string(), SQLite::OPEN_READONLY);
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM participants WHERE status = 'completed' AND study = 'learning-from-nothing'"),
              200);
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM consents WHERE agreed = 1"), 200);
    // 16 phases are submitted: consent, survey, tutorial, 4 x (intro, training, prompt), end check.
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM phase_results"), 200 * 16);
    // Background: 7 required items, end check: 1; attention checks answered as instructed.
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM survey_responses WHERE value IS NOT NULL"), 200 * 8);
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM survey_responses WHERE attention_check = 1 AND attention_pass = 1"), 200 * 2);
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM phase_results WHERE phase_type = 'prompt' AND "
                        "length(json_extract(result, '$.text')) > 0"),
              200 * 4);

    // Four chase sessions each, one per learner, each ended by "Finish training".
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM (SELECT participant_id FROM training_sessions GROUP BY participant_id "
                        "HAVING COUNT(*) = 4 AND COUNT(DISTINCT json_extract(block, '$.learner.type')) = 4)"),
              200);
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM training_sessions WHERE json_extract(block, '$.domain') = 'chase' AND "
                        "stop_reason = 'finish_button' AND ended_us IS NOT NULL"),
              200 * 4);
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM training_steps"), result.steps);
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM training_renders"), result.steps);
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM training_feedback"), result.presses);
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM training_suggestions"), 0);
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM training_steps WHERE optimal IS NULL"), 0);
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM training_feedback WHERE correct IS NULL"), 0);
    // Loftin et al. Table I and section V.C, measured as blocks.csv measures them.
    clicker::testing::expect_paper_statistics(c, "learning-from-nothing");
    // The stopping rule: patience (150 steps; the finish is pressed one response
    // delay later, within the next window at the latest), or a run of ten
    // optimal actions just before the finish.
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM training_sessions WHERE json_extract(summary, '$.steps') > 151"), 0);
    const int early = query_int(db, "SELECT COUNT(*) FROM training_sessions WHERE json_extract(summary, '$.steps') < 150");
    EXPECT_GT(early, 100);
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM training_sessions s WHERE json_extract(s.summary, '$.steps') < 150 AND ("
                        "(SELECT SUM(optimal) FROM training_steps t WHERE t.session_id = s.session_id AND "
                        " t.step_index BETWEEN json_extract(s.summary, '$.steps') - 10 AND json_extract(s.summary, '$.steps') - 1) = 10 OR "
                        "(SELECT SUM(optimal) FROM training_steps t WHERE t.session_id = s.session_id AND "
                        " t.step_index BETWEEN json_extract(s.summary, '$.steps') - 11 AND json_extract(s.summary, '$.steps') - 2) = 10)"),
              early);
    // The bonus rule (accuracy above 0.9 in every session) was evaluated for everyone, as the summaries say.
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM bonuses WHERE rule_id = 'policy_correct_over_90'"), 200);
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM bonuses WHERE eligible = 1"),
              query_int(db, "SELECT COUNT(*) FROM (SELECT participant_id FROM training_sessions GROUP BY participant_id "
                        "HAVING MIN(json_extract(summary, '$.accuracy')) > 0.9)"));

    // --table's per-learner rows: one per learner, 200 blocks each, with the chase columns.
    const auto table = simulate::learner_table(c.db_file);
    ASSERT_EQ(table.size(), 4u);
    for (const auto& row : table) {
        EXPECT_EQ(row.domain, "chase");
        EXPECT_EQ(row.blocks, 200) << row.learner;
        ASSERT_TRUE(row.mean_accuracy && row.correct_share) << row.learner;
        EXPECT_GT(*row.mean_accuracy, 0.25) << row.learner; // better than a random policy
        EXPECT_GT(*row.correct_share, 0.8) << row.learner; // a press is right unless the trainer erred (mean 0.085)
        EXPECT_FALSE(row.mean_wins) << row.learner;
    }

    std::map<std::string, int> analysis;
    clicker::testing::expect_complete_export(c.db_file, dir,
                                             {"participants", "consents", "phase_results", "survey_responses",
                                              "training_sessions", "training_steps", "training_feedback",
                                              "training_renders", "training_clock_samples", "bonuses"},
                                             analysis);
    EXPECT_EQ(analysis["steps.csv"], result.steps);
    EXPECT_EQ(analysis["blocks.csv"], 200 * 4);
    EXPECT_EQ(analysis["participants.csv"], 200);
}
