// 200 simulated participants through studies/need-for-speed: balanced
// assignment, every row a participant leaves (consent, screening, survey
// answers, phase results, training sessions with steps and feedback), and
// `clicker export` writes every row it stores.
#include "support/temp_dir.hpp"
#include "support/query_int.hpp"
#include "server/simulate/simulation.hpp"
#include "server_process.hpp"
#include "../simulate/simulate_test_support.hpp"

#include <SQLiteCpp/Database.h>
#include <gtest/gtest.h>


#include <algorithm>
#include <map>
#include <numeric>
#include <regex>
#include <sstream>

using namespace clicker;

namespace {

using clicker::testing::query_int;

simulate::SimulationConfig config(const std::filesystem::path& db, int participants, std::uint64_t seed)
{
    simulate::SimulationConfig c;
    c.study_dir = std::filesystem::path(CLICKER_SOURCE_DIR) / "studies" / "need-for-speed";
    c.db_file = db;
    c.participants = participants;
    c.seed = seed;
    c.trainers = simulate::default_trainers();
    bool found = false;
    EXPECT_EQ(simulate::apply_study_trainers(c.study_dir, c.trainers, found), "");
    EXPECT_TRUE(found); // the population fitted to the 2015 people
    return c;
}

// "out/tables/participants.csv: 200 rows" lines of `clicker export`.
std::map<std::string, int> exported_rows(const std::string& output)
{
    std::map<std::string, int> rows;
    const std::regex line(R"(([^\s:]+\.csv): (\d+) rows)");
    for (std::sregex_iterator it(output.begin(), output.end(), line), end; it != end; ++it) {
        rows[std::filesystem::path((*it)[1].str()).filename().string() +
             ((*it)[1].str().find("/tables/") != std::string::npos ? "@tables" : "")] = std::stoi((*it)[2].str());
    }
    return rows;
}

} // namespace

TEST(NeedForSpeedSimulation, TwoHundredParticipantsLeaveEveryRowAndExportCompletely)
{
    const auto dir = clicker::testing::fresh_temp_dir("nfs200");
    auto c = config(dir / "study.sqlite", 200, 11);
    // Everyone passes screening and understood the tutorial here, and presses
    // on every step of the verification (whose dog must be turned by
    // feedback). A trainer whose fitted epsilon (the 2015 people's: mean 0.25,
    // sd 0.11) is near or above 0.5 judges too many actions the wrong way
    // round to turn the dog, fails both attempts and is excluded, as such a
    // person would be: a few at most. Their cells are refilled, so balance
    // holds within one among those who completed.
    c.trainers.screening_pass = 1.0;
    c.trainers.verification_pass = 1.0;
    c.trainers.verification_attention = 1.0;
    const auto result = simulate::run_simulation(c);
    ASSERT_TRUE(result.problems.empty()) << result.problems.front();
    EXPECT_EQ(result.protocol_errors, 0) << result.first_protocol_error;
    const auto status = [&](const char* s) { return result.statuses.count(s) ? result.statuses.at(s) : 0; };
    const int n = status("completed");
    const int x = status("excluded");
    EXPECT_EQ(n + x, 200);
    EXPECT_LE(x, 3);
    ASSERT_EQ(result.cell_fill.size(), 8u); // {fast, slow} x {plain, instructed} x dog order
    const auto [lo, hi] = std::minmax_element(result.cell_fill.begin(), result.cell_fill.end());
    EXPECT_LE(*hi - *lo, 1);
    EXPECT_EQ(std::accumulate(result.cell_fill.begin(), result.cell_fill.end(), 0), n);

    SQLite::Database db(c.db_file.string(), SQLite::OPEN_READONLY);
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM participants WHERE status = 'completed' AND study = 'need-for-speed'"), n);
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM consents WHERE agreed = 1"), 200);
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM screenings WHERE passed = 1"), 200);
    const std::string of_completed = " participant_id IN (SELECT participant_id FROM participants WHERE status = 'completed')";
    // A trainer who understood may still see the dog miss the blue room within
    // 60 steps: that attempt fails and the second follows (one more result and block).
    const int retries = query_int(db, "SELECT COUNT(*) FROM training_sessions WHERE phase_type = 'verification' AND passed = 0");
    EXPECT_LE(retries, 20);
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM training_sessions WHERE phase_type = 'verification' AND passed = 0 AND "
                        "participant_id IN (SELECT participant_id FROM participants WHERE status = 'excluded')"),
              2 * x);
    // 23 phases; the completion is shown, not submitted: 22 results each.
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM phase_results WHERE" + of_completed), n * 22 + retries - 2 * x);
    // Background: 7 required items; post-training: 6 items, `comments` optional.
    EXPECT_EQ(query_int(db, "SELECT COUNT(DISTINCT participant_id) FROM survey_responses"), 200);
    EXPECT_GE(query_int(db, "SELECT COUNT(*) FROM survey_responses"), n * (7 + 5) + x * 7);
    EXPECT_LE(query_int(db, "SELECT COUNT(*) FROM survey_responses"), n * (7 + 6) + x * 7);
    // Tutorial, verification and six training blocks each (the excluded: a tutorial and two verifications).
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM training_sessions WHERE ended_us IS NOT NULL"), n * 8 + x + retries);
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM training_sessions WHERE phase_type = 'training'"), n * 6);
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM training_sessions WHERE phase_type = 'verification' AND passed = 1"), n);
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM training_sessions s WHERE NOT EXISTS "
                        "(SELECT 1 FROM training_steps t WHERE t.session_id = s.session_id)"),
              0);
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM training_steps"), result.steps);
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM training_feedback"), result.presses);
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM training_renders"), result.steps);
    // Every training block ended with the participant's "Finish training".
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM training_sessions WHERE phase_type = 'training' AND "
                        "stop_reason = 'finish_button'"),
              n * 6);
    // Each participant's two dogs: one constant (fixed) and one adaptive (sigmoid) speed, three blocks each.
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM (SELECT participant_id FROM training_sessions WHERE phase_type = 'training' "
                        "GROUP BY participant_id HAVING SUM(json_extract(block, '$.speed.model') = 'fixed') = 3 AND "
                        "SUM(json_extract(block, '$.speed.model') = 'sigmoid') = 3)"),
              n);
    // Every training block's prior came from a dog's language model, and each of the two sequence dogs
    // learned after each of its three blocks. The tutorial and verification dogs have the study's fixed
    // priors (they first head for the wrong room, so the participant's feedback is needed) and no model.
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM training_sessions WHERE "
                        "json_extract(block, '$.learner.task_prior.source') = 'given' AND "
                        "json_extract(block, '$.learner.task_prior.language.dog') IS NOT NULL"),
              n * 6);
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM training_sessions WHERE phase_type IN ('tutorial', 'verification') AND "
                        "json_extract(block, '$.learner.task_prior.source') = 'given' AND "
                        "json_extract(block, '$.learner.task_prior.language') IS NULL"),
              200 + n + retries);
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM language_models WHERE dog IN ('first', 'second')"), n * 6);
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM (SELECT participant_id FROM language_models GROUP BY participant_id "
                        "HAVING COUNT(DISTINCT dog) = 2)"),
              n);
    // Every tutorial showed its prompts as the dogs made them happen, and stored them.
    EXPECT_EQ(query_int(db, "SELECT COUNT(DISTINCT session_id) FROM training_tutorial_prompts"), 200);

    // The 2015 people's per-step feedback rates, within 0.03 (the fitted population, simulation.json).
    clicker::testing::expect_paper_statistics(c, "need-for-speed");

    const auto exported = clicker::testing::run_clicker({"export", "--db", c.db_file.string(), "--out", (dir / "out").string()});
    ASSERT_EQ(exported.exit_code, 0) << exported.output;
    const auto rows = exported_rows(exported.output);
    for (const char* table : {"participants", "consents", "phase_results", "survey_responses", "screenings",
                              "training_sessions", "training_steps", "training_feedback", "training_renders"}) {
        const auto it = rows.find(std::string(table) + ".csv@tables");
        ASSERT_NE(it, rows.end()) << table << " was not exported:\n" << exported.output;
        EXPECT_EQ(it->second, query_int(db, std::string("SELECT COUNT(*) FROM ") + table)) << table;
    }
}

TEST(NeedForSpeedSimulation, ScreenedOutAndExcludedParticipantsEndWithTheirOutcomes)
{
    const auto dir = clicker::testing::fresh_temp_dir("nfs-outcomes");
    auto c = config(dir / "study.sqlite", 40, 5);
    c.trainers.screening_pass = 0.5;
    c.trainers.verification_pass = 0.5;
    const auto result = simulate::run_simulation(c);
    ASSERT_TRUE(result.problems.empty()) << result.problems.front();
    ASSERT_TRUE(result.statuses.count("screened_out"));
    ASSERT_TRUE(result.statuses.count("excluded"));
    SQLite::Database db(c.db_file.string(), SQLite::OPEN_READONLY);
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM participants WHERE status = 'screened_out'"), result.statuses.at("screened_out"));
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM screenings WHERE passed = 0"), result.statuses.at("screened_out"));
    // Excluded: both verification attempts failed, and no training block followed.
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM (SELECT s.participant_id FROM training_sessions s JOIN participants p "
                        "ON p.participant_id = s.participant_id WHERE p.status = 'excluded' AND "
                        "s.phase_type = 'verification' AND s.passed = 0 GROUP BY s.participant_id HAVING COUNT(*) = 2)"),
              result.statuses.at("excluded"));
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM training_sessions s JOIN participants p ON p.participant_id = "
                        "s.participant_id WHERE p.status <> 'completed' AND s.phase_type = 'training'"),
              0);
}

// A pilot is reproducible: the same seed writes the same rows, every table,
// ids and timestamps included; another seed writes other rows.
TEST(NeedForSpeedSimulation, TheSameSeedWritesTheSameRows)
{
    const auto dir = clicker::testing::fresh_temp_dir("same-seed");
    const auto table_text = [](const std::filesystem::path& file) {
        SQLite::Database db(file.string(), SQLite::OPEN_READONLY);
        std::vector<std::string> tables;
        SQLite::Statement names(db, "SELECT name FROM sqlite_master WHERE type = 'table' ORDER BY name");
        while (names.executeStep()) {
            tables.push_back(names.getColumn(0).getString());
        }
        std::map<std::string, std::string> text;
        for (const auto& t : tables) {
            // Some tables are WITHOUT ROWID: compare the sorted rows.
            SQLite::Statement rows(db, "SELECT * FROM \"" + t + "\"");
            std::vector<std::string> lines;
            while (rows.executeStep()) {
                std::string line;
                for (int c = 0; c < rows.getColumnCount(); ++c) {
                    line += rows.getColumn(c).getText();
                    line += '\x1f';
                }
                lines.push_back(std::move(line));
            }
            std::sort(lines.begin(), lines.end());
            std::string& out = text[t];
            for (const auto& line : lines) {
                out += line + '\n';
            }
        }
        return text;
    };
    std::map<std::string, std::map<std::string, std::string>> runs;
    for (const auto& [name, seed] : std::vector<std::pair<std::string, std::uint64_t>>{{"a", 7}, {"b", 7}, {"c", 8}}) {
        const auto result = simulate::run_simulation(config(dir / (name + ".sqlite"), 6, seed));
        ASSERT_TRUE(result.problems.empty()) << result.problems.front();
        runs[name] = table_text(dir / (name + ".sqlite"));
    }
    ASSERT_GT(runs["a"].at("training_steps").size(), 1000U);
    for (const auto& [table, text] : runs["a"]) {
        EXPECT_EQ(text, runs["b"].at(table)) << table << " differs between two runs with seed 7";
    }
    EXPECT_NE(runs["a"].at("training_steps"), runs["c"].at("training_steps"));
    EXPECT_NE(runs["a"].at("participants"), runs["c"].at("participants"));
}
