// Training blocks: the format's checks, each bad field named by its JSON path.
#include "server/phases/block_check.hpp"

#include <gtest/gtest.h>

namespace {

using clicker::phases::check_block;
using nlohmann::json;

const clicker::study::StudyResources& catalog()
{
    static const clicker::study::StudyResources resources = [] {
        clicker::study::StudyResources r;
        r.environments = clicker::learner::cleanup::load_environments(std::filesystem::path(CLICKER_SOURCE_DIR) /
                                                                      "studies/need-for-speed/environments.json");
        return r;
    }();
    return resources;
}

json good_block()
{
    return json::parse(R"({
      "domain": "cleanup",
      "environment": "Move to the blue room",
      "learner": {"type": "goal_sabl", "policy": "exact"},
      "speed": {"model": "linear", "theta_f_ms": 500, "theta_s_ms": 2000},
      "keys": {"reward": "p", "punish": "n"},
      "stop": {"finish_button": true, "max_steps": 200}
    })");
}

std::string only_error_path(const json& block)
{
    const auto errors = check_block(block, "/phases/3/block", catalog());
    if (errors.size() != 1) {
        std::string all;
        for (const auto& e : errors) {
            all += e.path + ": " + e.message + "; ";
        }
        return "expected one error, got " + std::to_string(errors.size()) + ": " + all;
    }
    return errors.front().path;
}

TEST(BlockCheck, AcceptsTheLambdasBlock) { EXPECT_TRUE(check_block(good_block(), "/b", catalog()).empty()); }

TEST(BlockCheck, NamesTheMissingLearner)
{
    json b = good_block();
    b.erase("learner");
    EXPECT_EQ(only_error_path(b), "/phases/3/block/learner");
}

TEST(BlockCheck, NamesAnUnknownEnvironmentAndListsTheKnownOnes)
{
    json b = good_block();
    b["environment"] = "Move to the green room";
    const auto errors = check_block(b, "/b", catalog());
    ASSERT_EQ(errors.size(), 1U);
    EXPECT_EQ(errors[0].path, "/b/environment");
    EXPECT_NE(errors[0].message.find("Move to the yellow room"), std::string::npos);
}

TEST(BlockCheck, RejectsAWrongSpeedType)
{
    json b = good_block();
    b["speed"]["theta_f_ms"] = "fast";
    EXPECT_EQ(only_error_path(b), "/phases/3/block/speed/theta_f_ms");
}

TEST(BlockCheck, RejectsAFixedSpeedWithoutItsInterval)
{
    json b = good_block();
    b["speed"] = {{"model", "fixed"}};
    EXPECT_EQ(only_error_path(b), "/phases/3/block/speed/interval_ms");
}

TEST(BlockCheck, RejectsStrategyPriorsThatDoNotSumToOne)
{
    json b = good_block();
    b["learner"]["strategies"] = json::parse(R"([{"name":"a","mu_plus":0.7,"mu_minus":0.7,"epsilon":0.1,"prior":0.5},
                                                  {"name":"b","mu_plus":0.7,"mu_minus":0.8,"epsilon":0.1,"prior":0.4}])");
    EXPECT_EQ(only_error_path(b), "/phases/3/block/learner/strategies");
}

TEST(BlockCheck, RejectsABlockWithoutStopRule)
{
    json b = good_block();
    b["stop"] = json::object();
    EXPECT_EQ(only_error_path(b), "/phases/3/block/stop");
}

TEST(BlockCheck, RejectsClashingKeysAndTypos)
{
    json b = good_block();
    b["keys"] = {{"reward", "p"}, {"punish", "p"}};
    EXPECT_EQ(only_error_path(b), "/phases/3/block/keys");
    b = good_block();
    b["stop"]["max_step"] = 10;
    EXPECT_EQ(only_error_path(b), "/phases/3/block/stop/max_step");
}

TEST(BlockCheck, GivenTaskPriorMustCoverTheEnvironmentsTasks)
{
    json b = good_block();
    b["learner"]["task_prior"] = {{"source", "given"}, {"probabilities", {{"agentInRoom(agent0, room1)", 1.0}}}};
    EXPECT_EQ(only_error_path(b), "/phases/3/block/learner/task_prior/probabilities");
    b["learner"]["task_prior"]["probabilities"] = {{"agentInRoom(agent0, room1)", 0.7}, {"agentInRoom(agent0, room0)", 0.3}};
    EXPECT_TRUE(check_block(b, "/b", catalog()).empty());
}

TEST(BlockCheck, EachDomainRunsItsOwnLearners)
{
    json b = good_block();
    b["domain"] = "chase"; // with the Cleanup block's goal_sabl
    EXPECT_EQ(only_error_path(b), "/phases/3/block/learner/type");
    b["learner"] = {{"type", "m0"}};
    EXPECT_TRUE(check_block(b, "/b", catalog()).empty());
    b["learner"] = {{"type", "contextual_sabl"}}; // needs the one known strategy
    EXPECT_EQ(only_error_path(b), "/phases/3/block/learner/strategies");
    b["learner"]["strategies"] = {{{"name", "balanced"}, {"mu_plus", 0.2}, {"mu_minus", 0.2}, {"epsilon", 0.1}, {"prior", 1.0}}};
    EXPECT_TRUE(check_block(b, "/b", catalog()).empty());
    b["domain"] = "sokoban";
    b["learner"] = {{"type", "m0"}};
    EXPECT_EQ(only_error_path(b), "/phases/3/block/learner/type");
    b["learner"] = {{"type", "q_sfra"}, {"alpha", 0.1}, {"gamma", 0.9}, {"epsilon", 0.1}};
    b["stop"] = {{"max_steps", 200}};
    EXPECT_TRUE(check_block(b, "/b", catalog()).empty());
}

TEST(BlockCheck, ALanguagePriorNamesItsDogAndAnExistingPretrainedModel)
{
    json b = good_block();
    b["learner"]["task_prior"] = {{"source", "language"}};
    EXPECT_EQ(only_error_path(b), "/phases/3/block/learner/task_prior/dog");
    b["learner"]["task_prior"] = {{"source", "language"}, {"dog", "first"}};
    EXPECT_TRUE(check_block(b, "/phases/3/block", catalog()).empty());
    b["learner"]["task_prior"]["pretrained"] = "no_such_resource";
    EXPECT_EQ(only_error_path(b), "/phases/3/block/learner/task_prior/pretrained");
    b["learner"]["task_prior"] = {{"source", "language"}, {"dog", "first"}};
    b["learner"]["type"] = "scripted";
    b["learner"]["script"] = {"east"};
    EXPECT_EQ(only_error_path(b), "/phases/3/block/learner/task_prior/source");
}

TEST(BlockCheck, ScriptedActionsMustBeCleanupActions)
{
    json b = good_block();
    b["learner"] = {{"type", "scripted"}, {"script", {"east", "jump"}}};
    EXPECT_EQ(only_error_path(b), "/phases/3/block/learner/script/1");
}

} // namespace
