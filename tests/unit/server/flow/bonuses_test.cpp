// The study's bonus rules over a participant's stored block summaries,
// on hand-computed cases.
#include "server/flow/bonuses.hpp"

#include <gtest/gtest.h>

using namespace clicker;
using nlohmann::json;

namespace {

study::ResolvedPhase phase(int index, const std::string& type)
{
    study::ResolvedPhase p;
    p.index = index;
    p.type = type;
    return p;
}

study::BonusRule rule(std::string aggregate, std::string op, double threshold)
{
    study::BonusRule r;
    r.id = "accurate";
    r.metric = "accuracy";
    r.aggregate = std::move(aggregate);
    r.op = std::move(op);
    r.threshold = threshold;
    r.amount = "1.50";
    r.reason = "accurate training";
    return r;
}

// Three training blocks (0.5, 0.9, 0.7) and a tutorial (1.0) that must not count.
const flow::Participant::Phases phases{phase(0, "consent"), phase(1, "tutorial"), phase(2, "training"),
                                       phase(3, "training"), phase(4, "training"), phase(5, "completion")};
const std::map<int, flow::SummaryNumbers> results{
    {1, flow::summary_numbers_of({{"summary", {{"accuracy", 1.0}}}})},
    {2, flow::summary_numbers_of({{"summary", {{"accuracy", 0.5}, {"label", "not a number"}}}})},
    {3, flow::summary_numbers_of({{"stop_reason", "finish_button"}, {"summary", {{"accuracy", 0.9}}}})},
    {4, flow::summary_numbers_of({{"summary", {{"accuracy", 0.7}}}})}};

} // namespace

TEST(Bonuses, EachAggregateOverTheRulesPhaseType)
{
    const struct {
        const char* aggregate;
        double value;
    } cases[] = {{"max", 0.9}, {"min", 0.5}, {"mean", 0.7}, {"last", 0.7}};
    for (const auto& c : cases) {
        const auto b = flow::evaluate_bonuses({rule(c.aggregate, ">", 0.0)}, phases, results);
        ASSERT_EQ(b.size(), 1U);
        ASSERT_TRUE(b[0].value) << c.aggregate;
        EXPECT_NEAR(*b[0].value, c.value, 1e-12) << c.aggregate;
    }
}

TEST(Bonuses, TheThresholdDecidesEligibilityAndAmount)
{
    const auto met = flow::evaluate_bonuses({rule("mean", ">=", 0.69)}, phases, results);
    EXPECT_TRUE(met[0].eligible);
    EXPECT_EQ(met[0].amount, "1.50");
    const auto strict = flow::evaluate_bonuses({rule("mean", ">", 0.71)}, phases, results);
    EXPECT_FALSE(strict[0].eligible);
    EXPECT_EQ(strict[0].amount, "0");
    EXPECT_TRUE(flow::evaluate_bonuses({rule("min", "<", 0.6)}, phases, results)[0].eligible);
    EXPECT_FALSE(flow::evaluate_bonuses({rule("max", "<=", 0.8)}, phases, results)[0].eligible);
}

TEST(Bonuses, NoSummaryWithTheMetricMeansNoValueAndNoBonus)
{
    study::BonusRule r = rule("max", ">", 0.0);
    r.metric = "entered";
    const auto b = flow::evaluate_bonuses({r}, phases, results);
    ASSERT_EQ(b.size(), 1U);
    EXPECT_FALSE(b[0].value);
    EXPECT_FALSE(b[0].eligible);
    EXPECT_EQ(b[0].amount, "0");
    EXPECT_EQ(b[0].rule_id, "accurate");
    EXPECT_EQ(b[0].reason, "accurate training");
}

TEST(Bonuses, OnlyTheSummarysNumbersAreKept)
{
    const auto kept = flow::summary_numbers_of(
        json::parse(R"({"stop_reason": "finish_button", "passed": true,
                        "summary": {"steps": 60, "accuracy": 0.25, "beliefs": {"a": 0.5}, "label": "x", "ok": true}})"));
    EXPECT_EQ(kept, (flow::SummaryNumbers{{"accuracy", 0.25}, {"steps", 60.0}}));
    EXPECT_TRUE(flow::summary_numbers_of(json::parse("[1, 2]")).empty());
    EXPECT_TRUE(flow::summary_numbers_of(json::parse(R"({"summary": 3})")).empty());
    EXPECT_TRUE(flow::summary_numbers_of(json::value_t::discarded).empty());
}
