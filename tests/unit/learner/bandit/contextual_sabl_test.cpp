#include "learner/bandit/contextual_sabl.hpp"
#include "learner/chase/chase_task.hpp"
#include "learner/trainers/loftin_trainer.hpp"

#include <gtest/gtest.h>

#include <set>
#include <stdexcept>

namespace clicker::learner::bandit {
namespace {

const FeedbackStrategy k{"k", 0.2, 0.6, 0.1};

TEST(ContextualSabl, HandComputedPosterior)
{
    ContextualSabl s(2, 3, k, 0.0, Rng(1));
    s.update(0, 1, Feedback::reward);
    // p(+ | right) = 0.9 * 0.8 = 0.72, p(+ | wrong) = 0.1 * 0.8 = 0.08.
    Eigen::VectorXd p = s.action_distribution(0);
    EXPECT_NEAR(p(1), 0.72 / 0.88, 1e-14);
    EXPECT_NEAR(p(0), 0.08 / 0.88, 1e-14);
    EXPECT_NEAR(p(2), 0.08 / 0.88, 1e-14);
    s.update(0, 1, Feedback::none);
    // p(0 | right) = 0.9 * 0.2 + 0.1 * 0.6 = 0.24, p(0 | wrong) = 0.1 * 0.2 + 0.9 * 0.6 = 0.56.
    p = s.action_distribution(0);
    const double z = 0.72 * 0.24 + 2 * 0.08 * 0.56;
    EXPECT_NEAR(p(1), 0.72 * 0.24 / z, 1e-14); // 0.6585...
    EXPECT_NEAR(p(0), 0.08 * 0.56 / z, 1e-14);
    EXPECT_NEAR(p.sum(), 1.0, 1e-14);
    // The other observation is untouched.
    const Eigen::VectorXd q = s.action_distribution(1);
    EXPECT_NEAR(q(0), 1.0 / 3.0, 1e-15);
    EXPECT_EQ(s.map_actions(0), std::vector<ActionId>{1});
    EXPECT_EQ(s.map_action(0), 1u);
    EXPECT_EQ(s.choose_action(0), 1u); // no exploration
    // A punishment of the MAP action moves the mass to the other two.
    s.update(0, 1, Feedback::punish);
    s.update(0, 1, Feedback::punish);
    EXPECT_EQ(s.map_actions(0), (std::vector<ActionId>{0, 2}));
}

TEST(ContextualSabl, ObserveMatchesUpdate)
{
    ContextualSabl a(3, 4, k, 0.2, Rng(1));
    ContextualSabl b(3, 4, k, 0.2, Rng(1));
    a.observe(Transition{2, 3, 0, 0.0, false}, HumanInput{Feedback::punish, std::nullopt});
    b.update(2, 3, Feedback::punish);
    EXPECT_EQ(a.log_posterior(), b.log_posterior());
    a.reset();
    EXPECT_NEAR(a.action_distribution(2)(3), 0.25, 1e-15);
    EXPECT_THROW(a.update(3, 0, Feedback::none), std::invalid_argument);
    EXPECT_THROW(a.update(0, 4, Feedback::none), std::invalid_argument);
    EXPECT_THROW(ContextualSabl(3, 4, k, 1.5, Rng(1)), std::invalid_argument);
}

TEST(ContextualSabl, TiesAreBrokenAtRandom)
{
    ContextualSabl s(1, 4, k, 0.0, Rng(9));
    std::set<ActionId> seen;
    for (int i = 0; i < 200; ++i) {
        seen.insert(s.choose_action(0));
    }
    EXPECT_EQ(seen.size(), 4u);
}

TEST(ContextualSabl, LearnsTheChaseTask)
{
    const FeedbackStrategy rp{"R+/P+", 0.1, 0.1, 0.1};
    ContextualSabl s(chase::num_observations, chase::num_actions, rp, 0.2, Rng(4));
    trainers::LoftinTrainer trainer(&chase::ChaseTask::is_right, rp, trainers::ResponseDelay::gamma(), Rng(5));
    chase::ChaseTask task(Rng(6));
    const std::vector<ActionId> target = chase::target_policy();
    for (int step = 0; step < 400; ++step) {
        const StateId o = task.current();
        const Transition t = task.step(s.choose_action(o));
        s.observe(t, HumanInput{trainer.respond(t.state, t.action).feedback, std::nullopt});
    }
    for (StateId o = 0; o < chase::num_observations; ++o) {
        EXPECT_EQ(s.map_actions(o), std::vector<ActionId>{target[o]}) << "observation " << o;
    }
}

} // namespace
} // namespace clicker::learner::bandit
