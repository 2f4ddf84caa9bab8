#include "server/phases/kinds.hpp"
#include "server/researcher/plot_data.hpp"
#include "server/study/study.hpp"

#include <gtest/gtest.h>

using namespace clicker;

namespace {

study::Study with_phases(const char* phases)
{
    study::Study s;
    s.name = "x";
    s.phases = nlohmann::json::parse(phases);
    return s;
}

} // namespace

TEST(PlotKinds, FollowTheBlocksAndItemsAStudyHas)
{
    EXPECT_EQ(researcher::plot_kinds(with_phases(R"([{"type":"consent"}])")), std::vector<std::string>{});
    EXPECT_EQ(researcher::plot_kinds(with_phases(
                  R"([{"type":"training","block":{"domain":"cleanup","learner":{"type":"goal_sabl"}}}])")),
              std::vector<std::string>{"speed"});
    // Nested in a sequence, a Loftin learner and a Likert item.
    EXPECT_EQ(researcher::plot_kinds(with_phases(R"([{"type":"sequence","phases":[
                  {"type":"training","block":{"domain":"chase","learner":{"type":"isabl"}}},
                  {"type":"survey","items":[{"id":"q","type":"likert","scale":"agree5"}]}]}])")),
              (std::vector<std::string>{"strategy", "likert"}));
    EXPECT_EQ(researcher::plot_kinds(with_phases(
                  R"([{"type":"training","block":{"domain":"sokoban","input":"action","learner":{"type":"q_sfaa"}}}])")),
              std::vector<std::string>{"assignment"});
}

// No section for a paper the study does not replicate: need-for-speed's only
// Likert items are attention checks, so it gets Peng et al.'s plots and no
// questionnaire section (it showed an empty "Questionnaire answers (Raza et al.)").
TEST(PlotKinds, AttentionChecksAloneGiveNoQuestionnaireSection)
{
    EXPECT_EQ(researcher::plot_kinds(with_phases(R"([
                  {"type":"training","block":{"domain":"cleanup","learner":{"type":"goal_sabl"}}},
                  {"type":"survey","items":[{"id":"check","type":"likert","scale":"agree5","attention_check":{"expect":"4"}}]}])")),
              std::vector<std::string>{"speed"});
    EXPECT_EQ(researcher::plot_kinds(with_phases(
                  R"([{"type":"training","block":{"domain":"chase","learner":{"type":"m+0"}}}])")),
              std::vector<std::string>{"strategy"});
    const auto shipped = [](const char* name) {
        const auto load = study::load_study(std::filesystem::path(CLICKER_SOURCE_DIR) / "studies" / name, clicker::phases::standard_catalog());
        EXPECT_TRUE(load.study) << name;
        return load.study ? researcher::plot_kinds(*load.study) : std::vector<std::string>{};
    };
    EXPECT_EQ(shipped("need-for-speed"), std::vector<std::string>{"speed"});
    // Its learners come from the design ("learner": "$agent.learner"): it used to get no Loftin section at all.
    EXPECT_EQ(shipped("learning-from-nothing"), std::vector<std::string>{"strategy"});
    EXPECT_EQ(shipped("action-assignment"), (std::vector<std::string>{"assignment", "likert"}));
}
