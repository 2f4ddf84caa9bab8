// The switches for every reading where the papers and the authors' code
// differ (docs/STUDY_FORMAT.md, "Formula switches"), each pinned on a case
// computed by hand: the speed's entropy (normalised, as SABLAgent computes
// it, or natural, as Peng et al. Eq. 1 prints it), goal_sabl's strategy
// prior per block (reset or carry) and M-0/M+0's alpha (Loftin's 0.2).
#include "learner/bandit/numeric_baseline.hpp"
#include "learner/speed/entropy.hpp"
#include "server/training/block_spec.hpp"
#include "learner/cleanup/layout_json.hpp"
#include "learner/planning/environment_plans.hpp"
#include "server/training/cleanup_agent.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace clicker::training {
namespace {

using nlohmann::json;

json block(json learner, json speed)
{
    return {{"domain", "cleanup"},
            {"environment", "Move to the blue room"},
            {"learner", std::move(learner)},
            {"speed", std::move(speed)},
            {"stop", {{"finish_button", true}}}};
}

const json sigmoid = {{"model", "sigmoid"}, {"theta_f_ms", 500}, {"theta_s_ms", 2000}, {"centre", 0.5}, {"slope", 10}};

BlockSpec parsed(const json& b)
{
    const BlockParse p = parse_block(b, "/b");
    EXPECT_TRUE(p.errors.empty()) << (p.errors.empty() ? "" : p.errors[0].path + ": " + p.errors[0].message);
    return p.spec.value_or(BlockSpec{});
}

// P(a) = (0.5, 0.25, 0.25, 0, 0) over five applicable actions:
// natural H = 1.5 ln 2 = 1.039721, normalised H = 1.5 ln 2 / ln 5 = 0.646015.
// Sigmoid 0.5-2.0 s centred at 0.5, slope 10:
// normalised T = 0.5 + 1.5 / (1 + e^-1.46015) = 1.717333 s,
// natural    T = 0.5 + 1.5 / (1 + e^-5.39721) = 1.993237 s.
TEST(EntropySwitch, NormalisedByDefaultNaturalWhenAsked)
{
    Eigen::VectorXd p(5);
    p << 0.5, 0.25, 0.25, 0.0, 0.0;
    const BlockSpec normalised = parsed(block({{"type", "goal_sabl"}}, sigmoid));
    json natural_speed = sigmoid;
    natural_speed["entropy"] = "natural";
    const BlockSpec natural = parsed(block({{"type", "goal_sabl"}}, natural_speed));
    EXPECT_EQ(normalised.speed.entropy, learner::speed::EntropyBase::normalised);
    EXPECT_EQ(natural.speed.entropy, learner::speed::EntropyBase::natural);
    const double hn = learner::speed::action_entropy(p, 5, normalised.speed.entropy);
    const double he = learner::speed::action_entropy(p, 5, natural.speed.entropy);
    EXPECT_NEAR(hn, 0.646015, 1e-6);
    EXPECT_NEAR(he, 1.039721, 1e-6);
    EXPECT_NEAR(normalised.speed.interval_seconds(hn), 1.717333, 1e-6);
    EXPECT_NEAR(natural.speed.interval_seconds(he), 1.993237, 1e-6);
    // Linear: the natural H above 1 would pass theta_s; the paper's speed stays within [theta_f, theta_s].
    json linear = {{"model", "linear"}, {"theta_f_ms", 500}, {"theta_s_ms", 2000}, {"entropy", "natural"}};
    EXPECT_DOUBLE_EQ(parsed(block({{"type", "goal_sabl"}}, linear)).speed.interval_seconds(he), 2.0);
    EXPECT_NEAR(parsed(block({{"type", "goal_sabl"}}, linear)).speed.interval_seconds(0.5), 1.25, 1e-12);
    // A normalised H above 1 cannot happen and is refused.
    EXPECT_THROW((void)normalised.speed.interval_seconds(1.2), std::invalid_argument);
    json bad = sigmoid;
    bad["entropy"] = "log2";
    EXPECT_FALSE(parse_block(block({{"type", "goal_sabl"}}, bad), "/b").errors.empty());
}

TEST(StrategyPriorSwitch, ResetByDefaultCarryNeedsANamedDog)
{
    const json fixed = {{"model", "fixed"}, {"interval_ms", 1000}};
    EXPECT_EQ(parsed(block({{"type", "goal_sabl"}}, fixed)).learner.strategy_prior, StrategyPrior::reset);
    const json carried = {{"type", "goal_sabl"},
                          {"strategy_prior", "carry"},
                          {"task_prior", {{"source", "language"}, {"dog", "first"}}}};
    EXPECT_EQ(parsed(block(carried, fixed)).learner.strategy_prior, StrategyPrior::carry);
    // No dog: nothing to carry from.
    const auto orphan = parse_block(block({{"type", "goal_sabl"}, {"strategy_prior", "carry"}}, fixed), "/b");
    ASSERT_FALSE(orphan.errors.empty());
    EXPECT_EQ(orphan.errors[0].path, "/b/learner/strategy_prior");
}

// A carried block starts from the priors written into it: the learner's
// strategy marginal before any step is exactly those (here 0.2, 0.5, 0.3
// instead of the 2015 start 0.32, 0.36, 0.32).
TEST(StrategyPriorSwitch, ACarriedBlockStartsFromTheWrittenPriors)
{
    auto environments = learner::cleanup::load_environments(std::filesystem::path(CLICKER_SOURCE_DIR) /
                                                            "studies/need-for-speed/environments.json");
    const auto& env = environments.at(0);
    json learner = {{"type", "goal_sabl"},
                    {"strategy_prior", "carry"},
                    {"strategy_prior_from", {{"phase_index", 4}, {"attempt", 0}}},
                    {"task_prior", {{"source", "uniform"}}},
                    {"strategies",
                     {{{"name", "balanced"}, {"mu_plus", 0.75}, {"mu_minus", 0.75}, {"epsilon", 0.1}, {"prior", 0.2}},
                      {{"name", "R+/P-"}, {"mu_plus", 0.75}, {"mu_minus", 0.85}, {"epsilon", 0.1}, {"prior", 0.5}},
                      {{"name", "R-/P+"}, {"mu_plus", 0.85}, {"mu_minus", 0.75}, {"epsilon", 0.1}, {"prior", 0.3}}}}};
    learner["task_prior"] = {{"source", "given"},
                             {"probabilities", json::object()},
                             {"language", {{"dog", "first"}}}};
    for (const auto& t : env.task_hypotheses) {
        learner["task_prior"]["probabilities"][t] = 1.0 / static_cast<double>(env.task_hypotheses.size());
    }
    json b = block(learner, {{"model", "fixed"}, {"interval_ms", 1000}});
    b["environment"] = env.command;
    const BlockSpec spec = parsed(b);
    auto plans = std::make_shared<learner::planning::EnvironmentPlans>(env.layout, env.task_hypotheses);
    const CleanupAgent agent(spec, env, plans, 7);
    const json facts = agent.facts();
    EXPECT_DOUBLE_EQ(facts["strategy_beliefs"]["balanced"].get<double>(), 0.2);
    EXPECT_DOUBLE_EQ(facts["strategy_beliefs"]["R+/P-"].get<double>(), 0.5);
    EXPECT_DOUBLE_EQ(facts["strategy_beliefs"]["R-/P+"].get<double>(), 0.3);
}

// M-0 and M+0 default to Loftin's alpha 0.2: after one reward from h = 0,
// h = 0 + 0.2 (1 - 0) = 0.2 (with 0.1 it was 0.1); the block may set another.
TEST(AlphaSwitch, NumericBaselinesDefaultToLoftinsPointTwo)
{
    const json fixed = {{"model", "fixed"}, {"interval_ms", 2000}};
    json chase = {{"domain", "chase"}, {"speed", fixed}, {"stop", {{"finish_button", true}}}};
    for (const char* type : {"m0", "m+0"}) {
        chase["learner"] = {{"type", type}};
        const auto p = parse_block(chase, "/b");
        ASSERT_TRUE(p.spec) << type;
        EXPECT_DOUBLE_EQ(p.spec->learner.alpha, 0.2) << type;
        chase["learner"]["alpha"] = 0.1;
        EXPECT_DOUBLE_EQ(parse_block(chase, "/b").spec->learner.alpha, 0.1) << type;
    }
    chase["learner"] = {{"type", "tamer"}};
    EXPECT_DOUBLE_EQ(parse_block(chase, "/b").spec->learner.alpha, 0.1);
    learner::bandit::NumericBaseline m(1, 2, learner::bandit::NumericVariant::m_minus_0, learner::Rng(1), 0.2, 0.0);
    m.observe(learner::Transition{0, 1, 0, 0.0, false}, learner::HumanInput{learner::Feedback::reward, std::nullopt});
    EXPECT_DOUBLE_EQ(m.values()(0, 1), 0.2);
}

} // namespace
} // namespace clicker::training
