// The phase kinds of the study format: every type the format documents is
// in the catalog, each says how it ends, and the loader uses the catalog
// (an unknown type is refused, naming the known ones).
#include "server/phases/kinds.hpp"

#include "support/study_fixture.hpp"

#include <gtest/gtest.h>

using namespace clicker;

TEST(PhaseCatalog, HoldsEveryDocumentedTypeWithHowItEnds)
{
    const auto& catalog = clicker::phases::standard_catalog();
    const std::map<std::string, study::PhaseEnd> expected{
        {"consent", study::PhaseEnd::page},          {"colour_vision", study::PhaseEnd::page},
        {"survey", study::PhaseEnd::page},           {"instructions", study::PhaseEnd::page},
        {"prompt", study::PhaseEnd::page},           {"training", study::PhaseEnd::agent},
        {"tutorial", study::PhaseEnd::agent},        {"verification", study::PhaseEnd::agent},
        {"practice_control", study::PhaseEnd::practice}, {"practice_feedback", study::PhaseEnd::practice},
        {"completion", study::PhaseEnd::completion}};
    EXPECT_EQ(catalog.types().size(), expected.size());
    for (const auto& [type, end] : expected) {
        const study::PhaseKind* kind = catalog.find(type);
        ASSERT_NE(kind, nullptr) << type;
        EXPECT_EQ(kind->ends(), end) << type;
        EXPECT_EQ(catalog.runs_block(type), end == study::PhaseEnd::agent || end == study::PhaseEnd::practice) << type;
    }
    EXPECT_EQ(catalog.find("quiz"), nullptr);
    EXPECT_FALSE(catalog.runs_block("quiz"));
}

TEST(PhaseCatalog, KindsNameTheOutcomesTheyNeed)
{
    const auto& catalog = clicker::phases::standard_catalog();
    EXPECT_EQ(catalog.find("colour_vision")->required_outcomes(), std::vector<std::string>{"screened_out"});
    EXPECT_EQ(catalog.find("verification")->required_outcomes(), std::vector<std::string>{"excluded"});
    EXPECT_TRUE(catalog.find("training")->required_outcomes().empty());
}

TEST(PhaseCatalog, AVerificationIsTriedAgainThenExcludes)
{
    const auto* verification = clicker::phases::standard_catalog().find("verification");
    study::ResolvedPhase phase;
    phase.type = "verification";
    phase.shared_params = std::make_shared<const nlohmann::json>(nlohmann::json{{"attempts", 3}});
    EXPECT_EQ(verification->block_outcome(phase, 0, true), study::PhaseOutcome::next);
    EXPECT_EQ(verification->block_outcome(phase, 0, false), study::PhaseOutcome::retry);
    EXPECT_EQ(verification->block_outcome(phase, 1, false), study::PhaseOutcome::retry);
    EXPECT_EQ(verification->block_outcome(phase, 2, false), study::PhaseOutcome::excluded);
    EXPECT_EQ(clicker::phases::standard_catalog().find("training")->block_outcome(phase, 5, false), study::PhaseOutcome::next);
}

TEST(PhaseCatalog, ALoadedStudyKeepsTheCatalogItWasCheckedWith)
{
    const auto load = study::load_study(clicker::testing::shipped_study(), clicker::phases::standard_catalog());
    ASSERT_TRUE(load.study);
    EXPECT_EQ(load.study->phase_kinds, &clicker::phases::standard_catalog());
    // A catalog without surveys refuses the study's survey phase.
    study::PhaseCatalog small;
    for (const auto& type : clicker::phases::standard_catalog().types()) {
        if (type != "survey") {
            small.add(type, std::shared_ptr<const study::PhaseKind>(std::shared_ptr<const study::PhaseKind>{},
                                                                    clicker::phases::standard_catalog().find(type)));
        }
    }
    const auto refused = study::load_study(clicker::testing::shipped_study(), small);
    ASSERT_FALSE(refused.study);
    bool named = false;
    for (const auto& e : refused.errors) {
        named = named || e.message.find("unknown phase type 'survey'") != std::string::npos;
    }
    EXPECT_TRUE(named);
}
