// The export files on the hand-built fixture (export_fixture.cpp): every
// expected value is computed by hand from the fixture rows in the comments.
#include "csv_table.hpp"
#include "export_fixture.hpp"

#include "support/temp_dir.hpp"

#include "server/export/block_summary.hpp"
#include "server/export/study_export.hpp"
#include "server/export/table_export.hpp"
#include "server/storage/database.hpp"

#include <SQLiteCpp/Database.h>
#include <SQLiteCpp/Statement.h>

#include <gtest/gtest.h>

using namespace clicker;
using namespace clicker::exporting;
using clicker::testing::CsvTable;

namespace {

ExportOptions with_targets()
{
    ExportOptions o;
    o.target_tasks[{"nfs", clicker::testing::fixture_environment}] = clicker::testing::fixture_true_task;
    return o;
}

class ExportFiles : public ::testing::Test {
protected:
    void SetUp() override
    {
        dir_ = clicker::testing::fresh_temp_dir("export");
        clicker::testing::write_export_fixture(dir_ / "db.sqlite");
        written_ = export_study(dir_ / "db.sqlite", dir_ / "out", with_targets());
    }
    void TearDown() override { std::filesystem::remove_all(dir_); }
    [[nodiscard]] CsvTable file(const std::string& name) const { return CsvTable::read(dir_ / "out" / name); }

    std::filesystem::path dir_;
    std::vector<WrittenFile> written_;
};

} // namespace

TEST_F(ExportFiles, WritesEveryFileWithItsRowCount)
{
    std::vector<std::string> names;
    for (const auto& w : written_) {
        names.push_back(w.name);
    }
    EXPECT_EQ(names, (std::vector<std::string>{"steps.csv", "blocks.csv", "participants.csv", "responses.csv",
                                               "events.csv", "payments.csv", "codebook.csv"}));
    // 6 + 2 + 1 + 1 steps; 4 blocks; 3 participants; 7 answers; 7 events; 2 external IDs.
    EXPECT_EQ(written_[0].rows, 10u);
    EXPECT_EQ(written_[1].rows, 4u);
    EXPECT_EQ(written_[2].rows, 3u);
    EXPECT_EQ(written_[3].rows, 7u);
    EXPECT_EQ(written_[4].rows, 7u);
    EXPECT_EQ(written_[5].rows, 2u);
    for (const auto& w : written_) {
        EXPECT_EQ(file(w.name).rows.size(), w.rows) << w.name;
    }
}

TEST_F(ExportFiles, StepsCarryPressesRendersAndScoring)
{
    const CsvTable t = file("steps.csv");
    ASSERT_EQ(t.rows.size(), 10u);
    // s-1 step 0: one reward received 3.2 s, sent 3.0 s -> 200000 us; due 2999900 -> 100 us late.
    EXPECT_EQ(t.at(0, "participant_id"), "p-1");
    EXPECT_EQ(t.at(0, "study"), "nfs");
    EXPECT_EQ(t.at(0, "condition"), "fast");
    EXPECT_EQ(t.at(0, "session_id"), "s-1");
    EXPECT_EQ(t.at(0, "phase_id"), "training");
    EXPECT_EQ(t.at(0, "block_number"), "1");
    EXPECT_EQ(t.at(0, "environment"), "Move to the blue room");
    EXPECT_EQ(t.at(0, "learner"), "goal_sabl");
    EXPECT_EQ(t.at(0, "speed_model"), "fixed");
    EXPECT_EQ(t.at(0, "target_task"), "blue");
    EXPECT_EQ(t.at(0, "send_lateness_us"), "100");
    EXPECT_EQ(t.at(0, "reward_presses"), "1");
    EXPECT_EQ(t.at(0, "punish_presses"), "0");
    EXPECT_EQ(t.at(0, "credited_feedback"), "1");
    EXPECT_EQ(t.at(0, "first_press_latency_us"), "200000");
    // The sample with the least round trip (20000 us) gives offset -2000 ms:
    // drawn 1020.5 ms on the page -> (1020.5 + 2000) * 1000 us on the server line.
    EXPECT_EQ(t.at(0, "clock_offset_ms"), "-2000");
    EXPECT_EQ(t.at(0, "drawn_client_ms"), "1020.5");
    EXPECT_EQ(t.at(0, "drawn_us"), "3020500");
    // First press at page time 1200 ms, drawn at 1020.5 ms: 179.5 ms.
    EXPECT_EQ(t.at(0, "press_latency_from_draw_ms"), "179.5");
    EXPECT_EQ(t.at(0, "optimal"), "1");
    EXPECT_EQ(t.at(0, "feedback_correct"), "1");
    EXPECT_EQ(t.at(0, "suggestion_presses"), "0");
    // Step 1: reward then punish; the last (-1, correct) is credited; first press 3.6 s - 3.5 s.
    EXPECT_EQ(t.at(1, "reward_presses"), "1");
    EXPECT_EQ(t.at(1, "punish_presses"), "1");
    EXPECT_EQ(t.at(1, "credited_feedback"), "-1");
    EXPECT_EQ(t.at(1, "first_press_latency_us"), "100000");
    EXPECT_EQ(t.at(1, "press_latency_from_draw_ms"), "70");
    EXPECT_EQ(t.at(1, "feedback_correct"), "1");
    EXPECT_EQ(t.at(1, "optimal"), "0");
    EXPECT_EQ(t.at(1, "interval_ms"), "2000");
    // Step 2: a punishment of an optimal action (incorrect); no render report.
    EXPECT_EQ(t.at(2, "feedback_correct"), "0");
    EXPECT_EQ(t.at(2, "first_press_latency_us"), "300000");
    EXPECT_EQ(t.at(2, "drawn_us"), "<NULL>");
    EXPECT_EQ(t.at(2, "drawn_client_ms"), "<NULL>");
    EXPECT_EQ(t.at(2, "press_latency_from_draw_ms"), "<NULL>");
    // Step 3: no press, two suggestions, 250 ms paused, sent 10 us late.
    EXPECT_EQ(t.at(3, "first_press_latency_us"), "<NULL>");
    EXPECT_EQ(t.at(3, "feedback_correct"), "<NULL>");
    EXPECT_EQ(t.at(3, "credited_feedback"), "0");
    EXPECT_EQ(t.at(3, "suggestion_presses"), "2");
    EXPECT_EQ(t.at(3, "paused_us"), "250000");
    EXPECT_EQ(t.at(3, "send_lateness_us"), "10");
    EXPECT_EQ(t.at(3, "drawn_us"), "6010000");
    EXPECT_EQ(t.at(4, "press_latency_from_draw_ms"), "80");
    // Step 5: the press credited to step 9 (never stored) is not counted here.
    EXPECT_EQ(t.at(5, "reward_presses"), "0");
    EXPECT_EQ(t.at(5, "drawn_us"), "8520250");
    // s-2: hostile texts come back exactly; no clock sample -> no drawn_us.
    EXPECT_EQ(t.at(6, "condition"), "=slow");
    EXPECT_EQ(t.at(6, "state_before"), "=1+1");
    EXPECT_EQ(t.at(6, "action"), "-west");
    EXPECT_EQ(t.at(6, "state_after"), "line\nbreak, \"q\"");
    EXPECT_EQ(t.at(6, "speed_model"), "entropy");
    EXPECT_EQ(t.at(6, "target_task"), "blue"); // from the options: the block names none
    EXPECT_EQ(t.at(6, "drawn_client_ms"), "11");
    EXPECT_EQ(t.at(6, "drawn_us"), "<NULL>");
    EXPECT_EQ(t.at(6, "optimal"), "<NULL>");
    EXPECT_EQ(t.at(6, "phase_id"), "<NULL>"); // the phase was never submitted
    EXPECT_EQ(t.at(7, "state_before"), "@x");
    EXPECT_EQ(t.at(7, "action"), "+east");
    EXPECT_EQ(t.at(7, "state_after"), ""); // the empty text, not NULL
    EXPECT_EQ(t.at(7, "interval_ms"), "1500.5");
    // p-3's two blocks: ranks 1 and 2.
    EXPECT_EQ(t.at(8, "study"), "other");
    EXPECT_EQ(t.at(8, "block_number"), "1");
    EXPECT_EQ(t.at(8, "learner"), "scripted");
    EXPECT_EQ(t.at(9, "block_number"), "2");
    EXPECT_EQ(t.at(9, "target_task"), "<NULL>"); // study "other" has no target in the options
}

TEST_F(ExportFiles, BlocksCarryThePapersMetrics)
{
    const CsvTable t = file("blocks.csv");
    ASSERT_EQ(t.rows.size(), 4u);
    // s-1: MAP is blue (strictly) after steps 1, 3, 4, 5; the tie at step 0 is not (one tie).
    // First discovered at step 1: 2 actions, 500000 us after step 0.
    // From step 3 on it stays: 4 actions, 6000010 - 3000000 us.
    EXPECT_EQ(t.at(0, "session_id"), "s-1");
    EXPECT_EQ(t.at(0, "total_actions"), "6");
    EXPECT_EQ(t.at(0, "trained"), "1");
    EXPECT_EQ(t.at(0, "first_optimal_step"), "1");
    EXPECT_EQ(t.at(0, "actions_to_optimal"), "2");
    EXPECT_EQ(t.at(0, "wall_time_to_optimal_us"), "500000");
    EXPECT_EQ(t.at(0, "stable_optimal_step"), "3");
    EXPECT_EQ(t.at(0, "actions_to_stable_optimal"), "4");
    EXPECT_EQ(t.at(0, "wall_time_to_stable_optimal_us"), "3000010");
    EXPECT_EQ(t.at(0, "map_ties"), "1");
    EXPECT_EQ(t.at(0, "speed_condition"), "constant 500 ms"); // the speed, not the counterbalancing cell
    // Credited feedback on steps 0 (500 ms), 1 (2000 ms), 2 (500 ms), 4 (500 ms).
    EXPECT_EQ(t.at(0, "explicit_feedback"), "4");
    EXPECT_EQ(t.at(0, "explicit_feedback_fast"), "3");
    EXPECT_EQ(t.at(0, "explicit_feedback_slow"), "1");
    EXPECT_EQ(t.at(0, "fast_steps"), "3");
    EXPECT_EQ(t.at(0, "slow_steps"), "3");
    EXPECT_EQ(t.at(0, "fast_below_ms"), "1250");
    // Presses: rewards seq 0, 1, 4, 5 (the late one too); punishments seq 2, 3.
    EXPECT_EQ(t.at(0, "reward_presses"), "4");
    EXPECT_EQ(t.at(0, "punish_presses"), "2");
    EXPECT_EQ(t.at(0, "scored_actions"), "6");
    EXPECT_EQ(t.at(0, "optimal_actions"), "4");
    // Optimal steps 0 (+1), 2 (-1), 4 (+1), 5 (0): mu+ = 1/4. Non-optimal 1 (-1), 3 (0): mu- = 1/2.
    // R+ (0.25 < 0.5), P- (0.5 is not < 0.5). Errors: step 2 only, of 4 explicit: 0.25.
    EXPECT_EQ(t.at(0, "mu_plus"), "0.25");
    EXPECT_EQ(t.at(0, "mu_minus"), "0.5");
    EXPECT_EQ(t.at(0, "strategy"), "R+/P-");
    EXPECT_EQ(t.at(0, "trainer_error"), "0.25");
    // Scored presses: seq 0, 2, 4 correct; 1, 3 wrong; 5 unscored. Two correct suggestions.
    EXPECT_EQ(t.at(0, "correct_presses"), "3");
    EXPECT_EQ(t.at(0, "wrong_presses"), "2");
    EXPECT_EQ(t.at(0, "suggestions"), "2");
    EXPECT_EQ(t.at(0, "correct_suggestions"), "2");
    EXPECT_EQ(t.at(0, "wrong_suggestions"), "0");
    // Halves of the 6 scored steps. First 0-2: optimal 0 (+1), 2 (-1) -> mu+ 0 (R+); non-optimal
    // 1 (-1) -> mu- 0 (P+). Second 3-5: optimal 4 (+1), 5 (0) -> mu+ 0.5 (R-); 3 (0) -> mu- 1 (P-).
    EXPECT_EQ(t.at(0, "strategy_first_half"), "R+/P+");
    EXPECT_EQ(t.at(0, "strategy_second_half"), "R-/P-");
    EXPECT_EQ(t.at(1, "correct_presses"), "0");
    EXPECT_EQ(t.at(1, "strategy_first_half"), "<NULL>");
    EXPECT_EQ(t.at(0, "stop_reason"), "finish_button");
    EXPECT_EQ(t.at(0, "ended_us"), "8900000");
    // s-2: target from the options; blue 0.3 then 0.8: optimal from step 1, 4600000 - 4100005.
    EXPECT_EQ(t.at(1, "trained"), "1");
    EXPECT_EQ(t.at(1, "first_optimal_step"), "1");
    EXPECT_EQ(t.at(1, "actions_to_optimal"), "2");
    EXPECT_EQ(t.at(1, "wall_time_to_optimal_us"), "499995");
    EXPECT_EQ(t.at(1, "fast_steps"), "1"); // 1000 ms < 1250 ms; 1500.5 ms is slow
    EXPECT_EQ(t.at(1, "slow_steps"), "1");
    EXPECT_EQ(t.at(1, "scored_actions"), "0");
    EXPECT_EQ(t.at(1, "mu_plus"), "<NULL>");
    EXPECT_EQ(t.at(1, "strategy"), "<NULL>");
    EXPECT_EQ(t.at(1, "trainer_error"), "<NULL>");
    EXPECT_EQ(t.at(1, "stop_reason"), "<NULL>"); // still running
    // s-3: no task marginal (scripted learner): no MAP metrics.
    EXPECT_EQ(t.at(2, "trained"), "<NULL>");
    EXPECT_EQ(t.at(2, "first_optimal_step"), "<NULL>");
    EXPECT_EQ(t.at(2, "stable_optimal_step"), "<NULL>");
    EXPECT_EQ(t.at(2, "map_ties"), "<NULL>");
    EXPECT_EQ(t.at(2, "phase_type"), "tutorial");
    // s-4: one silent non-optimal action: mu- = 1, mu+ undefined, so no class.
    EXPECT_EQ(t.at(3, "mu_minus"), "1");
    EXPECT_EQ(t.at(3, "mu_plus"), "<NULL>");
    EXPECT_EQ(t.at(3, "strategy"), "<NULL>");
}

TEST(ExportBlocks, WithoutTheTrueTaskTheMapMetricsAreEmpty)
{
    const auto dir = clicker::testing::fresh_temp_dir("export");
    clicker::testing::write_export_fixture(dir / "db.sqlite");
    auto db = storage::open_database(dir / "db.sqlite", storage::Access::read_only);
    const auto blocks = block_summaries(*db, ExportOptions{});
    ASSERT_EQ(blocks.size(), 4u);
    EXPECT_TRUE(blocks[0].map_known); // s-1 names its target_task
    EXPECT_EQ(blocks[0].metrics.actions_to_optimal, 2u);
    EXPECT_EQ(blocks[0].metrics.actions_to_stable_optimal, 4u);
    EXPECT_FALSE(blocks[1].map_known); // s-2 names none
    EXPECT_FALSE(blocks[1].metrics.first_optimal_step);
    EXPECT_EQ(blocks[1].metrics.total_actions, 2u);
    std::filesystem::remove_all(dir);
}

TEST_F(ExportFiles, ParticipantsWideWithBonusAndDurations)
{
    const CsvTable t = file("participants.csv");
    ASSERT_EQ(t.rows.size(), 3u);
    // The items in flow order, then by id; age is real (34 and 27.5), mood integer (only 4).
    const std::vector<std::string> items(t.header.end() - 4, t.header.end());
    EXPECT_EQ(items, (std::vector<std::string>{"background.age", "background.gender", "background.hobbies",
                                               "background.mood"}));
    EXPECT_EQ(t.at(0, "participant_id"), "p-1");
    EXPECT_EQ(t.at(0, "condition"), "fast");
    EXPECT_EQ(t.at(0, "cell"), "0");
    EXPECT_EQ(t.at(0, "orders"), "[{\"sequence\":\"blocks\",\"order\":[1,0]}]");
    EXPECT_EQ(t.at(0, "status"), "completed");
    EXPECT_EQ(t.at(0, "consent_version"), "consent-v1");
    EXPECT_EQ(t.at(0, "consent_agreed"), "1");
    EXPECT_EQ(t.at(0, "duration_us"), "8000000");     // 9000000 - 1000000
    EXPECT_EQ(t.at(0, "time_on_pages_ms"), "21500");  // 1500 + 20000 (+ NULL)
    EXPECT_EQ(t.at(0, "training_blocks"), "1");
    EXPECT_EQ(t.at(0, "bonus_cents"), "175");         // 1.50 + 0.25, the ineligible rule not
    EXPECT_EQ(t.at(0, "bonus_currency"), "GBP");
    EXPECT_EQ(t.at(0, "background.age"), "34");
    EXPECT_EQ(t.at(0, "background.gender"), "=woman");
    EXPECT_EQ(t.at(0, "background.hobbies"), "[\"a\",\"b, c\"]");
    EXPECT_EQ(t.at(0, "background.mood"), "<NULL>"); // skipped
    EXPECT_EQ(t.at(1, "background.age"), "27.5");
    EXPECT_EQ(t.at(1, "background.mood"), "4");
    EXPECT_EQ(t.at(1, "bonus_cents"), "<NULL>");
    EXPECT_EQ(t.at(1, "duration_us"), "<NULL>");
    EXPECT_EQ(t.at(1, "condition"), "=slow");
    EXPECT_EQ(t.at(1, "orders"), "<NULL>");
    EXPECT_EQ(t.at(2, "study"), "other");
    EXPECT_EQ(t.at(2, "training_blocks"), "2");
    EXPECT_EQ(t.at(2, "time_on_pages_ms"), "<NULL>");
    EXPECT_EQ(t.at(2, "background.age"), "<NULL>");
}

TEST_F(ExportFiles, ResponsesLongWithWordingAndTimes)
{
    const CsvTable t = file("responses.csv");
    ASSERT_EQ(t.rows.size(), 7u);
    EXPECT_EQ(t.at(0, "item_id"), "age");
    EXPECT_EQ(t.at(0, "value"), "34");
    EXPECT_EQ(t.at(0, "value_number"), "34");
    EXPECT_EQ(t.at(0, "wording"), "Your age in years");
    EXPECT_EQ(t.at(0, "phase_id"), "background");
    EXPECT_EQ(t.at(0, "submitted_us"), "1200000");
    EXPECT_EQ(t.at(0, "time_on_page_ms"), "20000");
    EXPECT_EQ(t.at(1, "value"), "=woman");
    EXPECT_EQ(t.at(1, "value_number"), "<NULL>");
    EXPECT_EQ(t.at(2, "value"), "[\"a\",\"b, c\"]");
    EXPECT_EQ(t.at(2, "other_text"), "knitting, \"fast\"");
    EXPECT_EQ(t.at(3, "item_id"), "mood");
    EXPECT_EQ(t.at(3, "value"), "<NULL>");
    EXPECT_EQ(t.at(3, "attention_check"), "1");
    EXPECT_EQ(t.at(3, "attention_pass"), "0");
    EXPECT_EQ(t.at(4, "participant_id"), "p-2");
    EXPECT_EQ(t.at(4, "value_number"), "27.5");
    EXPECT_EQ(t.at(4, "condition"), "=slow");
}

TEST_F(ExportFiles, EventsInTimeOrderWithPausesAndReconnects)
{
    const CsvTable t = file("events.csv");
    ASSERT_EQ(t.rows.size(), 7u);
    std::vector<std::string> events;
    for (std::size_t r = 0; r < t.rows.size(); ++r) {
        events.push_back(t.at(r, "participant_id") + ":" + t.at(r, "event"));
    }
    EXPECT_EQ(events, (std::vector<std::string>{"p-1:started", "p-1:assigned", "p-1:pause_hidden", "p-1:finished",
                                                "p-2:started", "p-2:pause_disconnected", "p-2:abandoned"}));
    EXPECT_EQ(t.at(2, "source"), "training");
    EXPECT_EQ(t.at(2, "session_id"), "s-1");
    EXPECT_EQ(t.at(2, "step_index"), "3");
    EXPECT_EQ(t.at(2, "duration_us"), "250000");
    EXPECT_EQ(t.at(2, "phase_index"), "2");
    EXPECT_EQ(t.at(5, "at_us"), "4600000");
    EXPECT_EQ(t.at(5, "duration_us"), "300000");
    EXPECT_EQ(t.at(0, "detail"), "{\"source\":\"prolific\"}");
    EXPECT_EQ(t.at(0, "session_id"), "<NULL>");
}

TEST_F(ExportFiles, PaymentsIsTheOnlyFileWithExternalIds)
{
    const CsvTable t = file("payments.csv");
    ASSERT_EQ(t.rows.size(), 2u);
    // Prolific's bulk bonus: the first two columns are participant_id,amount.
    EXPECT_EQ(t.header[0], "participant_id");
    EXPECT_EQ(t.header[1], "amount");
    EXPECT_EQ(t.at(0, "participant_id"), "PROLIFIC-AAA");
    EXPECT_EQ(t.at(0, "amount"), "1.75");
    EXPECT_EQ(t.at(0, "currency"), "GBP");
    EXPECT_EQ(t.at(0, "completed"), "1");
    EXPECT_EQ(t.at(0, "session_ref"), "SESSION-1");
    EXPECT_EQ(t.at(1, "participant_id"), "PROLIFIC-BBB");
    EXPECT_EQ(t.at(1, "amount"), "<NULL>");
    EXPECT_EQ(t.at(1, "status"), "abandoned");
    EXPECT_EQ(t.at(1, "completed"), "0");
    // It never links a panel ID to the research UUID.
    const std::string payments = clicker::testing::read_text(dir_ / "out" / "payments.csv");
    EXPECT_EQ(payments.find("p-1"), std::string::npos);
    // No other file (the raw tables included) holds a panel ID or a participant's token.
    export_tables(dir_ / "db.sqlite", dir_ / "out" / "tables");
    std::size_t files = 0;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(dir_ / "out")) {
        if (!entry.is_regular_file() || entry.path().filename() == "payments.csv") {
            continue;
        }
        ++files;
        const std::string text = clicker::testing::read_text(entry.path());
        EXPECT_EQ(text.find("PROLIFIC-"), std::string::npos) << entry.path();
        EXPECT_EQ(text.find("tok-secret"), std::string::npos) << entry.path();
    }
    EXPECT_GT(files, 10u);
    EXPECT_FALSE(std::filesystem::exists(dir_ / "out" / "tables" / "external_ids.csv"));
    EXPECT_FALSE(std::filesystem::exists(dir_ / "out" / "tables" / "researchers.csv"));
    EXPECT_TRUE(std::filesystem::exists(dir_ / "out" / "tables" / "participants.csv"));
}

TEST_F(ExportFiles, EveryHeaderEqualsTheCodebook)
{
    const CsvTable codebook = file("codebook.csv");
    EXPECT_EQ(codebook.header, (std::vector<std::string>{"file", "column", "type", "unit", "allowed", "meaning"}));
    for (const auto& w : written_) {
        std::vector<std::string> listed;
        for (std::size_t r = 0; r < codebook.rows.size(); ++r) {
            if (codebook.at(r, "file") == w.name) {
                listed.push_back(codebook.at(r, "column"));
                const std::string type = codebook.at(r, "type");
                EXPECT_TRUE(type == "integer" || type == "real" || type == "text" || type == "boolean") << type;
                EXPECT_NE(codebook.at(r, "meaning"), "") << w.name << " " << listed.back();
            }
        }
        EXPECT_EQ(file(w.name).header, listed) << w.name;
    }
}

TEST_F(ExportFiles, NumbersRoundTripExactlyAgainstTheDatabase)
{
    // Every stored step value comes back exactly: texts byte for byte, reals
    // to the same double, integers to the same integer.
    const CsvTable t = file("steps.csv");
    auto db = storage::open_database(dir_ / "db.sqlite", storage::Access::read_only);
    SQLite::Statement q(*db, "SELECT s.session_id, s.step_index, s.state_before, s.action, s.state_after, s.entropy, "
                             "s.interval_ms, s.scheduled_us, s.sent_us, s.closed_us FROM training_steps s "
                             "JOIN training_sessions t USING (session_id) ORDER BY t.participant_id, t.phase_index, "
                             "s.step_index");
    std::size_t r = 0;
    while (q.executeStep()) {
        ASSERT_LT(r, t.rows.size());
        EXPECT_EQ(t.at(r, "session_id"), q.getColumn(0).getString());
        EXPECT_EQ(std::stoll(t.at(r, "step_index")), q.getColumn(1).getInt64());
        EXPECT_EQ(t.at(r, "state_before"), q.getColumn(2).getString());
        EXPECT_EQ(t.at(r, "action"), q.getColumn(3).getString());
        EXPECT_EQ(t.at(r, "state_after"), q.getColumn(4).getString());
        EXPECT_EQ(std::stod(t.at(r, "entropy")), q.getColumn(5).getDouble());
        EXPECT_EQ(std::stod(t.at(r, "interval_ms")), q.getColumn(6).getDouble());
        EXPECT_EQ(std::stoll(t.at(r, "scheduled_us")), q.getColumn(7).getInt64());
        EXPECT_EQ(std::stoll(t.at(r, "sent_us")), q.getColumn(8).getInt64());
        EXPECT_EQ(std::stoll(t.at(r, "closed_us")), q.getColumn(9).getInt64());
        ++r;
    }
    EXPECT_EQ(r, t.rows.size());
}

TEST_F(ExportFiles, FormulaTextIsNeutralisedInTheRawBytes)
{
    const std::string steps = clicker::testing::read_text(dir_ / "out" / "steps.csv");
    EXPECT_EQ(steps.find(",=1+1,"), std::string::npos);
    EXPECT_NE(steps.find(",'=1+1,"), std::string::npos);
    EXPECT_NE(steps.find(",'-west,"), std::string::npos);
    EXPECT_NE(steps.find(",'@x,"), std::string::npos);
    EXPECT_NE(steps.find(",'+east,"), std::string::npos);
    EXPECT_NE(steps.find(",'=slow,"), std::string::npos);
    const std::string participants = clicker::testing::read_text(dir_ / "out" / "participants.csv");
    EXPECT_NE(participants.find(",'=woman,"), std::string::npos);
    // Numbers are never given an apostrophe: the negative offset stays a number.
    EXPECT_NE(steps.find(",-2000,"), std::string::npos);
}

TEST_F(ExportFiles, OneStudyOnly)
{
    ExportOptions only = with_targets();
    only.study = "other";
    const auto w = export_study(dir_ / "db.sqlite", dir_ / "other", only);
    EXPECT_EQ(w[0].rows, 2u); // s-3 and s-4, one step each
    EXPECT_EQ(w[1].rows, 2u);
    EXPECT_EQ(w[2].rows, 1u);
    EXPECT_EQ(w[3].rows, 0u);
    EXPECT_EQ(w[5].rows, 0u);
    const CsvTable t = CsvTable::read(dir_ / "other" / "steps.csv");
    EXPECT_EQ(t.at(0, "participant_id"), "p-3");
    // No survey item was answered in "other": participants.csv has only the fixed columns.
    const CsvTable p = CsvTable::read(dir_ / "other" / "participants.csv");
    EXPECT_EQ(p.header.back(), "bonus_currency");
}

TEST_F(ExportFiles, ProgressCountsRowsOfEveryFile)
{
    std::map<std::string, std::pair<std::size_t, std::size_t>> last;
    std::size_t calls = 0;
    export_study(dir_ / "db.sqlite", dir_ / "again", with_targets(),
                 [&](const std::string& f, std::size_t done, std::size_t total) {
                     ++calls;
                     EXPECT_LE(done, total) << f;
                     last[f] = {done, total};
                 });
    EXPECT_GE(calls, 7u);
    EXPECT_EQ(last["steps.csv"], (std::pair<std::size_t, std::size_t>{10, 10}));
    EXPECT_EQ(last["blocks.csv"], (std::pair<std::size_t, std::size_t>{4, 4}));
    EXPECT_EQ(last["events.csv"], (std::pair<std::size_t, std::size_t>{7, 7}));
    EXPECT_EQ(last["payments.csv"], (std::pair<std::size_t, std::size_t>{2, 2}));
}
