// Flows are a pure function of (study, cell, seed): the same seed gives the
// same flow, random orders vary with the seed, counterbalanced orders follow the cell.
#include "server/study/flow_resolver.hpp"
#include "server/phases/kinds.hpp"
#include "server/study/study.hpp"

#include "support/study_fixture.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <set>

using namespace clicker::study;
using nlohmann::json;

namespace {

// The shipped study with a LAMBDAS-like design: a constant and an adaptive
// dog in counterbalanced order, three environments in random order inside each.
Study lambdas_like()
{
    json doc = json::parse(clicker::testing::read_text(clicker::testing::shipped_study() / "study.json"));
    doc["design"] = {
        {"assignment", "balanced"},
        {"between",
         {{{"name", "constant"},
           {"levels", {{{"id", "fast"}, {"values", {{"constant_ms", 500}}}}, {{"id", "slow"}, {"values", {{"constant_ms", 2000}}}}}}},
          {{"name", "adaptive"},
           {"levels", {{{"id", "plain"}, {"values", {{"adaptive_ms", 1000}}}}, {{"id", "instructed"}, {"values", {{"adaptive_ms", 1200}}}}}}}}},
        {"within",
         {{{"name", "dog"},
           {"order", "permutation"},
           {"items", {{{"id", "constant"}, {"values", {{"ms", "constant"}}}}, {{"id", "adaptive"}, {"values", {{"ms", "adaptive"}}}}}}},
          {{"name", "env"},
           {"order", "random"},
           {"items",
            {{{"id", "yellow"}, {"values", {{"command", "Move to the yellow room"}}}},
             {{"id", "chair"}, {"values", {{"command", "Move the blue chair to the purple room"}}}},
             {{"id", "bag"}, {"values", {{"command", "Move the red bag to the blue room"}}}}}}}}}};
    json training = doc["phases"][2];
    training["block"]["environment"] = "$env.command";
    training["block"]["speed"]["interval_ms"] = {{"$select", "dog.ms"},
                                                 {"cases", {{"constant", "$condition.constant_ms"}, {"adaptive", "$condition.adaptive_ms"}}}};
    training["id"] = "train";
    json inner_env = {{"type", "sequence"}, {"over", "env"}, {"phases", {training}}};
    json dogs = {{"type", "sequence"}, {"over", "dog"}, {"phases", {inner_env}}};
    doc["phases"][2] = dogs;
    const auto load = load_study(clicker::testing::study_folder_with(doc.dump()), clicker::phases::standard_catalog());
    EXPECT_TRUE(load.study) << (load.errors.empty() ? "" : load.errors[0].path + ": " + load.errors[0].message);
    return load.study ? *load.study : Study{};
}

std::vector<std::string> environments(const ResolvedFlow& f)
{
    std::vector<std::string> out;
    for (const auto& p : f.phases) {
        if (p.type == "training") {
            out.push_back(p.params()["block"]["environment"].get<std::string>());
        }
    }
    return out;
}

} // namespace

TEST(Resolver, SequencesExpandWithReferencesResolved)
{
    const Study s = lambdas_like();
    ASSERT_EQ(s.cells.size(), 8u);
    std::vector<StudyError> errors;
    const auto flow = resolve_flow(s, s.cells[0], 42, errors);
    EXPECT_TRUE(errors.empty());
    ASSERT_EQ(flow.phases.size(), 3u + 6u);
    EXPECT_EQ(flow.phases[2].id, "train.1.1");
    EXPECT_EQ(flow.phases[7].id, "train.2.3");
    // Cell 0: fast constant first (500 ms) for three blocks, then the adaptive dog.
    EXPECT_EQ(flow.phases[2].params()["block"]["speed"]["interval_ms"], 500);
    EXPECT_EQ(flow.phases[5].params()["block"]["speed"]["interval_ms"], 1000);
    for (std::size_t i = 0; i < flow.phases.size(); ++i) {
        EXPECT_EQ(flow.phases[i].index, static_cast<int>(i));
    }
    // Each dog sees every environment once.
    const auto envs = environments(flow);
    EXPECT_EQ(std::set<std::string>(envs.begin(), envs.begin() + 3).size(), 3u);
    EXPECT_EQ(std::set<std::string>(envs.begin() + 3, envs.end()).size(), 3u);
}

TEST(Resolver, TheSameSeedReproducesTheFlow)
{
    const Study s = lambdas_like();
    std::vector<StudyError> errors;
    for (std::uint64_t seed = 0; seed < 20; ++seed) {
        const auto a = resolve_flow(s, s.cells[3], seed, errors);
        const auto b = resolve_flow(s, s.cells[3], seed, errors);
        ASSERT_EQ(a.phases.size(), b.phases.size());
        for (std::size_t i = 0; i < a.phases.size(); ++i) {
            EXPECT_EQ(a.phases[i].params(), b.phases[i].params());
            EXPECT_EQ(a.phases[i].seed, b.phases[i].seed);
        }
        EXPECT_EQ(a.orders, b.orders);
    }
}

TEST(Resolver, RandomOrdersVaryWithTheSeedAndBetweenSequences)
{
    const Study s = lambdas_like();
    std::vector<StudyError> errors;
    std::set<std::vector<std::string>> seen;
    int differ_inside = 0;
    for (std::uint64_t seed = 0; seed < 60; ++seed) {
        const auto envs = environments(resolve_flow(s, s.cells[0], seed, errors));
        seen.insert({envs.begin(), envs.begin() + 3});
        differ_inside += std::vector<std::string>(envs.begin(), envs.begin() + 3) != std::vector<std::string>(envs.begin() + 3, envs.end());
    }
    EXPECT_EQ(seen.size(), 6u); // all 3! orders occur
    EXPECT_GT(differ_inside, 30); // the second dog usually gets a new order
}

TEST(Resolver, CounterbalancedOrderFollowsTheCell)
{
    const Study s = lambdas_like();
    std::vector<StudyError> errors;
    for (std::size_t c = 0; c < s.cells.size(); ++c) {
        const auto flow = resolve_flow(s, s.cells[c], 7, errors);
        const auto& order = flow.orders[0]["order"];
        EXPECT_EQ(order[0].get<std::string>(), s.cells[c].orders[0][0] == 0 ? "constant" : "adaptive");
    }
}
