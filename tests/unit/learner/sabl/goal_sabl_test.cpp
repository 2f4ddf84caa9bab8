#include "learner/sabl/goal_sabl.hpp"
#include "learner/sabl/strategy_set.hpp"

#include "fake_task_policy.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <stdexcept>

namespace clicker::learner::sabl {
namespace {

using testing::FakeTaskPolicy;

constexpr std::size_t n_actions = 4;

// Two tasks over three states; in state 0 both want action 0, in state 1
// task A wants 1 and task B wants 2, in state 2 both want 3.
TaskPolicies two_tasks()
{
    return {std::make_shared<FakeTaskPolicy>(std::vector<ActionId>{0, 1, 3}, n_actions),
            std::make_shared<FakeTaskPolicy>(std::vector<ActionId>{0, 2, 3}, n_actions)};
}

Eigen::VectorXd vec(std::initializer_list<double> xs)
{
    Eigen::VectorXd v(static_cast<Eigen::Index>(xs.size()));
    Eigen::Index i = 0;
    for (double x : xs) {
        v(i++) = x;
    }
    return v;
}

GoalSabl make_learner(std::uint64_t seed = 7)
{
    return GoalSabl(two_tasks(), {"A", "B"}, vec({0.5, 0.5}), default_2015_strategies(), n_actions, Rng(seed));
}

TEST(StrategySet, Defaults2015)
{
    const StrategySet s = default_2015_strategies();
    ASSERT_EQ(s.strategies.size(), 3u);
    EXPECT_EQ(s.strategies[0].name, "balanced");
    EXPECT_EQ(s.strategies[1].name, "R+/P-");
    EXPECT_EQ(s.strategies[2].name, "R-/P+");
    EXPECT_DOUBLE_EQ(s.strategies[1].mu_minus, 0.85);
    EXPECT_DOUBLE_EQ(s.strategies[2].mu_plus, 0.85);
    EXPECT_DOUBLE_EQ(s.prior(1), 0.36);
    EXPECT_EQ(s.index_of("R-/P+"), 2u);
    EXPECT_THROW((void)s.index_of("nope"), std::invalid_argument);
    EXPECT_NO_THROW(validate(s));
    StrategySet bad = s;
    bad.prior(0) = 0.5;
    EXPECT_THROW(validate(bad), std::invalid_argument);
}

// learner-algorithms.md 1.5: priors 0.32/0.36/0.32; step 1 (both tasks
// right, no feedback) gives strategies 0.3067/0.3497/0.3436, step 2 (A
// right, B wrong, no feedback) gives tasks 0.49984/0.50016.
TEST(GoalSabl, WorkedExampleFromTheLogs)
{
    GoalSabl g = make_learner();
    g.update(0, 0, Feedback::none);
    // p(0 | right) = (1-eps) mu+ + eps mu-: balanced 0.75, R+/P- 0.76, R-/P+ 0.84.
    const double w0 = 0.32 * 0.75, w1 = 0.36 * 0.76, w2 = 0.32 * 0.84;
    const double z = w0 + w1 + w2; // 0.7824
    const Eigen::VectorXd s1 = g.strategy_marginal();
    EXPECT_NEAR(s1(0), w0 / z, 1e-15);
    EXPECT_NEAR(s1(1), w1 / z, 1e-15);
    EXPECT_NEAR(s1(2), w2 / z, 1e-15);
    EXPECT_NEAR(s1(0), 0.3067, 5e-5);
    EXPECT_NEAR(s1(1), 0.3497, 5e-5);
    EXPECT_NEAR(s1(2), 0.3436, 5e-5);
    EXPECT_NEAR(g.task_marginal()(0), 0.5, 1e-15);

    g.update(1, 1, Feedback::none);
    // p(0 | wrong) = eps mu+ + (1-eps) mu-: balanced 0.75, R+/P- 0.84, R-/P+ 0.76.
    const double a = w0 * 0.75 + w1 * 0.76 + w2 * 0.84; // 0.613728
    const double b = w0 * 0.75 + w1 * 0.84 + w2 * 0.76; // 0.614112
    const Eigen::VectorXd t2 = g.task_marginal();
    EXPECT_NEAR(t2(0), a / (a + b), 1e-15);
    EXPECT_NEAR(t2(1), b / (a + b), 1e-15);
    EXPECT_NEAR(t2(0), 0.49984, 5e-6);
    EXPECT_NEAR(t2(1), 0.50016, 5e-6);
    // The joint is exact, not a product of marginals: P(A, R+/P-) = 0.5 w1 0.76 / (0.5 (a + b)).
    EXPECT_NEAR(g.joint()(0, 1), w1 * 0.76 / (a + b), 1e-15);
    EXPECT_NEAR(g.joint().sum(), 1.0, 1e-15);
}

TEST(GoalSabl, RewardAndPunishMoveTheTaskPosterior)
{
    GoalSabl g = make_learner();
    g.update(1, 1, Feedback::reward); // A right, B wrong
    // balanced: right 0.9 * 0.25, wrong 0.1 * 0.25; R+/P- same mu+; R-/P+ 0.15.
    const double a = 0.32 * 0.9 * 0.25 + 0.36 * 0.9 * 0.25 + 0.32 * 0.9 * 0.15;
    const double b = 0.32 * 0.1 * 0.25 + 0.36 * 0.1 * 0.25 + 0.32 * 0.1 * 0.15;
    EXPECT_NEAR(g.task_marginal()(0), a / (a + b), 1e-15);
    EXPECT_EQ(g.most_likely_task(), 0u);
    EXPECT_EQ(g.choose_action(1), 1u);

    g.update(1, 1, Feedback::punish);
    g.update(1, 1, Feedback::punish);
    EXPECT_EQ(g.most_likely_task(), 1u);
    EXPECT_EQ(g.choose_action(1), 2u);
}

TEST(GoalSabl, GreedyTieGoesToTheFirstTask)
{
    GoalSabl g = make_learner();
    EXPECT_EQ(g.most_likely_task(), 0u);
    EXPECT_EQ(g.choose_action(1), 1u); // task A's action
    // Reorder the tasks: the tie now goes to B's policy.
    GoalSabl h(TaskPolicies{two_tasks()[1], two_tasks()[0]}, {"B", "A"}, vec({0.5, 0.5}),
               default_2015_strategies(), n_actions, Rng(1));
    EXPECT_EQ(h.choose_action(1), 2u);
}

TEST(GoalSabl, ActionDistributionIsTheTaskMixture)
{
    GoalSabl g(two_tasks(), {"A", "B"}, vec({0.25, 0.75}), default_2015_strategies(), n_actions, Rng(3));
    const Eigen::VectorXd p = g.action_distribution(1);
    ASSERT_EQ(p.size(), 4);
    EXPECT_DOUBLE_EQ(p(0), 0.0);
    EXPECT_DOUBLE_EQ(p(1), 0.25);
    EXPECT_DOUBLE_EQ(p(2), 0.75);
    EXPECT_DOUBLE_EQ(p(3), 0.0);
    const Eigen::VectorXd q = g.action_distribution(2);
    EXPECT_DOUBLE_EQ(q(3), 1.0);
    g.update(1, 2, Feedback::reward);
    g.update(1, 1, Feedback::none);
    EXPECT_NEAR(g.action_distribution(1).sum(), 1.0, 1e-15);
    EXPECT_NEAR(g.action_distribution(1)(2), g.task_marginal()(1), 1e-15);
}

TEST(GoalSabl, ObserveUsesStateActionAndFeedback)
{
    GoalSabl g = make_learner();
    GoalSabl h = make_learner();
    g.observe(Transition{1, 2, 2, 0.0, false}, HumanInput{Feedback::reward, std::nullopt});
    h.update(1, 2, Feedback::reward);
    EXPECT_EQ(g.joint(), h.joint());
    EXPECT_GT(g.task_marginal()(1), 0.5);
}

TEST(GoalSabl, IsRightIsQueriedOncePerTaskPerStep)
{
    auto a = std::make_shared<FakeTaskPolicy>(std::vector<ActionId>{0}, 2);
    auto b = std::make_shared<FakeTaskPolicy>(std::vector<ActionId>{1}, 2);
    GoalSabl g(TaskPolicies{a, b}, {"a", "b"}, vec({0.5, 0.5}), default_2015_strategies(), 2, Rng(1));
    g.update(0, 0, Feedback::none);
    g.update(0, 1, Feedback::reward);
    EXPECT_EQ(a->queries, 2u);
    EXPECT_EQ(b->queries, 2u);
}

TEST(GoalSabl, DeterministicForTheSameInputs)
{
    GoalSabl g = make_learner(11);
    GoalSabl h = make_learner(11);
    const Feedback fs[] = {Feedback::reward, Feedback::none, Feedback::punish, Feedback::none, Feedback::reward};
    for (int i = 0; i < 50; ++i) {
        const StateId s = static_cast<StateId>(i % 3);
        const ActionId a = g.choose_action(s);
        EXPECT_EQ(a, h.choose_action(s));
        g.update(s, (a + static_cast<ActionId>(i)) % n_actions, fs[i % 5]);
        h.update(s, (a + static_cast<ActionId>(i)) % n_actions, fs[i % 5]);
    }
    EXPECT_EQ(g.joint(), h.joint()); // bitwise
}

TEST(GoalSabl, DropAndRestoreStrategy)
{
    GoalSabl g = make_learner();
    g.update(1, 1, Feedback::reward);
    const Eigen::VectorXd tasks_before = g.task_marginal();
    const Eigen::VectorXd strat_before = g.strategy_marginal();

    const StrategySet saved = g.drop_strategy("R+/P-");
    ASSERT_EQ(saved.strategies.size(), 3u);
    EXPECT_EQ(saved.prior, strat_before);
    ASSERT_EQ(g.num_strategies(), 2u);
    EXPECT_EQ(g.strategies()[0].name, "balanced");
    EXPECT_EQ(g.strategies()[1].name, "R-/P+");
    const double rest = strat_before(0) + strat_before(2);
    const Eigen::VectorXd s = g.strategy_marginal();
    EXPECT_NEAR(s(0), strat_before(0) / rest, 1e-15);
    EXPECT_NEAR(s(1), strat_before(2) / rest, 1e-15);
    // The joint is rebuilt as the product of the marginals.
    EXPECT_DOUBLE_EQ(g.joint()(1, 0), tasks_before(1) * (strat_before(0) / rest));
    EXPECT_NEAR(g.task_marginal()(0), tasks_before(0), 1e-15);

    // The step update runs over the two remaining strategies.
    g.update(1, 1, Feedback::none);
    EXPECT_NEAR(g.joint().sum(), 1.0, 1e-15);

    g.restore_strategies(saved);
    ASSERT_EQ(g.num_strategies(), 3u);
    EXPECT_NEAR(g.strategy_marginal()(1), strat_before(1), 1e-15);
    EXPECT_THROW((void)g.drop_strategy("nope"), std::invalid_argument);
}

TEST(GoalSabl, ResetAndSetTasks)
{
    GoalSabl g = make_learner();
    g.update(1, 1, Feedback::punish);
    g.reset(vec({0.2, 0.8}), vec({0.5, 0.25, 0.25}));
    EXPECT_DOUBLE_EQ(g.joint()(1, 2), 0.8 * 0.25);
    EXPECT_EQ(g.most_likely_task(), 1u);

    auto only = std::make_shared<FakeTaskPolicy>(std::vector<ActionId>{2, 2, 2}, n_actions);
    g.set_tasks(TaskPolicies{only}, {"C"}, vec({1.0}), vec({0.32, 0.36, 0.32}));
    EXPECT_EQ(g.num_tasks(), 1u);
    EXPECT_EQ(g.task_names()[0], "C");
    EXPECT_EQ(g.choose_action(0), 2u);
    EXPECT_THROW(g.set_tasks(TaskPolicies{only}, {"C"}, vec({0.5, 0.5}), vec({0.32, 0.36, 0.32})),
                 std::invalid_argument);
    EXPECT_EQ(g.num_tasks(), 1u); // a rejected call changes nothing
}

TEST(GoalSabl, SetJointIsValidated)
{
    GoalSabl g = make_learner();
    Eigen::MatrixXd j(2, 3);
    j << 0.1, 0.1, 0.1, 0.2, 0.2, 0.3;
    g.set_joint(j);
    EXPECT_EQ(g.joint(), j);
    EXPECT_NEAR(g.task_marginal()(1), 0.7, 1e-15);
    EXPECT_NEAR(g.strategy_marginal()(2), 0.4, 1e-15);
    EXPECT_THROW(g.set_joint(Eigen::MatrixXd::Constant(3, 2, 1.0 / 6)), std::invalid_argument);
    j(0, 0) = -0.1;
    EXPECT_THROW(g.set_joint(j), std::invalid_argument);
    EXPECT_THROW(g.set_joint(Eigen::MatrixXd::Constant(2, 3, 0.2)), std::invalid_argument);
}

TEST(GoalSabl, ConstructorValidates)
{
    EXPECT_THROW(GoalSabl(two_tasks(), {"A"}, vec({0.5, 0.5}), default_2015_strategies(), n_actions, Rng(1)),
                 std::invalid_argument);
    EXPECT_THROW(GoalSabl(two_tasks(), {"A", "B"}, vec({0.5, 0.6}), default_2015_strategies(), n_actions, Rng(1)),
                 std::invalid_argument);
    EXPECT_THROW(GoalSabl(TaskPolicies{nullptr}, {"A"}, vec({1.0}), default_2015_strategies(), n_actions, Rng(1)),
                 std::invalid_argument);
    EXPECT_THROW(GoalSabl(TaskPolicies{}, {}, Eigen::VectorXd(0), default_2015_strategies(), n_actions, Rng(1)),
                 std::invalid_argument);
    EXPECT_THROW(GoalSabl(two_tasks(), {"A", "B"}, vec({0.5, 0.5}), default_2015_strategies(), 0, Rng(1)),
                 std::invalid_argument);
}

// A subnormal likelihood: the plain products lose most of their digits, the
// log-space rescue keeps the ratio of the prior.
TEST(GoalSabl, SubnormalStepIsRenormalisedInLogSpace)
{
    StrategySet s;
    s.strategies = {FeedbackStrategy{"tiny", 0.0, 0.0, 1e-320}};
    s.prior = vec({1.0});
    GoalSabl g(two_tasks(), {"A", "B"}, vec({0.3, 0.7}), s, n_actions, Rng(1));
    g.update(0, 0, Feedback::punish); // both right: p(-) = eps, 1e-320
    EXPECT_NEAR(g.task_marginal()(0), 0.3, 1e-12);
    EXPECT_NEAR(g.task_marginal()(1), 0.7, 1e-12);
}

TEST(GoalSabl, ImpossibleEventKeepsThePosterior)
{
    StrategySet s;
    s.strategies = {FeedbackStrategy{"always silent", 1.0, 1.0, 0.0}};
    s.prior = vec({1.0});
    GoalSabl g(two_tasks(), {"A", "B"}, vec({0.3, 0.7}), s, n_actions, Rng(1));
    g.update(1, 1, Feedback::reward);
    EXPECT_DOUBLE_EQ(g.task_marginal()(0), 0.3);
    EXPECT_DOUBLE_EQ(g.task_marginal()(1), 0.7);
}

} // namespace
} // namespace clicker::learner::sabl
