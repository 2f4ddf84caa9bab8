#pragma once
// SABL for a contextual bandit with a known feedback strategy (Loftin et
// al., AAAI 2014; rtloftin/SABL GammaFixedAgent): every observation keeps
// its own categorical posterior over which action is right, updated by
// Bayes with the strategy's likelihood. The agent acts epsilon-greedily on
// the MAP action, ties broken at random.

#include "learner/core/feedback_model.hpp"
#include "learner/core/learner.hpp"

#include <Eigen/Core>

#include <vector>

namespace clicker::learner::bandit {

class ContextualSabl final : public Learner {
public:
    // Throws std::invalid_argument for zero observations or actions, an
    // invalid strategy, or explore_epsilon outside [0, 1].
    ContextualSabl(std::size_t num_observations, std::size_t num_actions, FeedbackStrategy strategy,
                   double explore_epsilon, Rng rng);

    [[nodiscard]] std::size_t num_actions() const override { return static_cast<std::size_t>(log_post_.cols()); }
    // With probability explore_epsilon a uniform action, else the MAP action.
    ActionId choose_action(StateId o) override;
    // Uses step.state, step.action and input.feedback.
    void observe(const Transition& step, const HumanInput& input) override;
    // The posterior P(lambda(o) = a | F).
    [[nodiscard]] Eigen::VectorXd action_distribution(StateId o) const override;

    // P(lambda(o) = b) <- P(lambda(o) = b) p(f | b == a), renormalised, in log space.
    // An event impossible under every b leaves the posterior unchanged.
    void update(StateId o, ActionId a, Feedback f);
    // A MAP action, ties at random.
    ActionId map_action(StateId o);
    // All MAP actions.
    [[nodiscard]] std::vector<ActionId> map_actions(StateId o) const;
    // log P(lambda(o) = a | F), normalised per row.
    [[nodiscard]] const Eigen::MatrixXd& log_posterior() const { return log_post_; }
    // Back to the uniform prior.
    void reset();

private:
    void check(StateId o) const;

    FeedbackStrategy strategy_;
    double explore_;
    Rng rng_;
    Eigen::MatrixXd log_post_;
};

} // namespace clicker::learner::bandit
