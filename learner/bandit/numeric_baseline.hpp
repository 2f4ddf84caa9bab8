#pragma once
// The numeric-reward baselines of Loftin et al.'s user studies
// (rtloftin/SABL TAMERAgent): a table h(o, a) pulled toward the feedback
// value, +1 for reward and -1 for punishment. M-0 ignores silence; M+0
// (the "cobot" flag) treats it as a 0 and pulls h toward 0. The agent acts
// epsilon-greedily on h, ties broken at random.

#include "learner/core/learner.hpp"

#include <Eigen/Core>

namespace clicker::learner::bandit {

enum class NumericVariant {
    m_minus_0, // f = 0 ignored ("TAMER" in the authors' code)
    m_plus_0,  // f = 0 means h -= alpha h ("COBOT")
};

class NumericBaseline final : public Learner {
public:
    // Throws std::invalid_argument for zero observations or actions, alpha
    // outside (0, 1], or explore_epsilon outside [0, 1].
    NumericBaseline(std::size_t num_observations, std::size_t num_actions, NumericVariant variant, Rng rng,
                    double alpha = 0.2, double explore_epsilon = 0.2);

    [[nodiscard]] std::size_t num_actions() const override { return static_cast<std::size_t>(h_.cols()); }
    ActionId choose_action(StateId o) override;
    // Uses step.state, step.action and input.feedback.
    void observe(const Transition& step, const HumanInput& input) override;
    // These learners hold no belief over the right action, so Pr(a = a* | o)
    // is taken as the distribution of their greedy choice: uniform over the
    // actions with the largest h(o, .), 0 elsewhere (exploration excluded).
    [[nodiscard]] Eigen::VectorXd action_distribution(StateId o) const override;

    // f = +1: h += alpha (1 - h); f = -1: h += alpha (-1 - h); f = 0: see the variant.
    void update(StateId o, ActionId a, Feedback f);
    [[nodiscard]] const Eigen::MatrixXd& values() const { return h_; }
    [[nodiscard]] NumericVariant variant() const { return variant_; }
    void reset() { h_.setZero(); }

private:
    void check(StateId o) const;

    NumericVariant variant_;
    Rng rng_;
    double alpha_;
    double explore_;
    Eigen::MatrixXd h_;
};

} // namespace clicker::learner::bandit
