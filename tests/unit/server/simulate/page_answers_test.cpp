// The simulated pages' answers pass the server's own submission check for
// every page of need-for-speed, attention checks included (an attentive
// reader picks the point the wording quotes), and the colour check passes
// exactly when the simulated participant sees the colours.
#include "server/phases/colour_plates.hpp"
#include "server/phases/kinds.hpp"
#include "server/flow/submission.hpp"
#include "server/simulate/page_answers.hpp"
#include "server/study/study.hpp"
#include "server/study/study_summary.hpp"

#include <gtest/gtest.h>

using namespace clicker;
using nlohmann::json;

namespace {

struct PageAnswersFixture {
    study::Study s;
    std::vector<study::ResolvedPhase> phases;
    PageAnswersFixture()
    {
        auto load = study::load_study(std::filesystem::path(CLICKER_SOURCE_DIR) / "studies" / "need-for-speed", clicker::phases::standard_catalog());
        EXPECT_TRUE(load.study) << study::format_errors(load.errors);
        s = *load.study;
        std::vector<study::StudyError> errors;
        phases = study::resolve_flow(s, s.cells[0], 7, errors).phases;
    }
    // The phase as GET /api/flow shows it (scales expanded, expected answers removed).
    json view_of(const study::ResolvedPhase& p, const json& plates) const
    {
        json params = p.params();
        if (p.type == "survey") {
            for (auto& item : params["items"]) {
                if (item.contains("scale")) {
                    item["points"] = s.scales[item["scale"].get<std::string>()];
                }
                item.erase("attention_check");
            }
        }
        if (p.type == "colour_vision") {
            params["plates"] = phases::public_plates(plates);
        }
        return {{"index", p.index}, {"type", p.type}, {"params", params}, {"attempt", 0}};
    }
    json plates_of(const study::ResolvedPhase& p) const
    {
        return phases::generate_plates(p.seed, p.params().value("red_green_plates", 1), p.params()["task_colours"]);
    }
};

} // namespace

TEST(PageAnswers, EverySubmittedPageOfNeedForSpeedPassesTheServersCheck)
{
    PageAnswersFixture f;
    learner::Rng rng(3);
    int surveys = 0;
    for (int round = 0; round < 20; ++round) { // random answers: try many
        for (const auto& p : f.phases) {
            if (f.s.phase_kinds->runs_block(p.type) || p.type == "completion") {
                continue;
            }
            const json plates = p.type == "colour_vision" ? f.plates_of(p) : json();
            const json body = simulate::answer_phase(clicker::phases::standard_catalog(), f.view_of(p, plates), {true, true, 1234.0}, rng);
            const auto check = flow::check_submission(p, f.s, body);
            ASSERT_TRUE(check.ok) << p.id << ": " << check.errors.dump() << "\n" << body.dump();
            EXPECT_EQ(check.outcome, study::PhaseOutcome::next) << p.id;
            if (p.type == "survey") {
                ++surveys;
                for (const auto& item : check.result["items"]) {
                    if (item.value("attention_check", false)) {
                        EXPECT_TRUE(item.value("attention_pass", false)) << item.dump();
                    }
                }
                EXPECT_EQ(check.result["time_on_page_ms"], 1234.0);
            }
        }
    }
    EXPECT_EQ(surveys, 20 * 2);
}

TEST(PageAnswers, ConsentDeclineAndColourBlindnessGiveTheirOutcomes)
{
    PageAnswersFixture f;
    learner::Rng rng(5);
    const auto& consent = f.phases.at(0);
    EXPECT_EQ(flow::check_submission(consent, f.s, simulate::answer_phase(clicker::phases::standard_catalog(), f.view_of(consent, {}), {false, true, 0}, rng))
                  .outcome,
              study::PhaseOutcome::declined);
    const auto& colour = f.phases.at(1);
    ASSERT_EQ(colour.type, "colour_vision");
    const json plates = f.plates_of(colour);
    // Guessing on six red-green plates (with five needed) fails with these seeds.
    const auto check = flow::check_submission(
        colour, f.s, simulate::answer_phase(clicker::phases::standard_catalog(), f.view_of(colour, plates), {true, false, 0}, rng));
    ASSERT_TRUE(check.ok) << check.errors.dump();
    EXPECT_EQ(check.outcome, study::PhaseOutcome::screened_out);
    EXPECT_EQ(check.result["control_correct"], true);
}
