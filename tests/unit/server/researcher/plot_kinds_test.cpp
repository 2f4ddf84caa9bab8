#include "server/researcher/plot_data.hpp"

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
