#pragma once
// I-SABL (Loftin et al., AAAI 2014; rtloftin/SABL GammaEMInferenceAgent):
// SABL when the trainer's strategy (mu+, mu-) is unknown. EM alternates
// between the policy lambda and a posterior over (mu+, mu-) with a uniform
// prior on [0,1]^2, integrated on a grid (left Riemann sum, resolution 10,
// cell width 0.1, the (0,0) point moved to (0.01, 0.01)). The Java needed
// BigDecimal for the grid weights; here they stay in log space.

#include "learner/core/learner.hpp"

#include <Eigen/Core>

#include <deque>
#include <optional>
#include <vector>

namespace clicker::learner::bandit {

struct IsablOptions {
    double trainer_epsilon = 0.1;   // the assumed trainer error, in (0, 1)
    double explore_epsilon = 0.2;   // P(uniform random action)
    std::size_t resolution = 10;    // grid points per axis
    std::size_t max_iterations = 100;
    // Count silent events only among the last `window` events (all if unset).
    std::optional<std::size_t> window;
};

class ISabl final : public Learner {
public:
    // Throws std::invalid_argument for zero observations or actions,
    // trainer_epsilon outside (0, 1), explore_epsilon outside [0, 1],
    // resolution 0, max_iterations 0 or window 0.
    ISabl(std::size_t num_observations, std::size_t num_actions, IsablOptions options, Rng rng);

    [[nodiscard]] std::size_t num_actions() const override { return num_actions_; }
    // With probability explore_epsilon a uniform action, else lambda(o).
    ActionId choose_action(StateId o) override;
    // Records (step.state, step.action, input.feedback), then runs EM.
    void observe(const Transition& step, const HumanInput& input) override;
    // P(lambda(o) = a | F, mu) with mu the posterior mean of (mu+, mu-)
    // under the current lambda (the contextual-SABL posterior given that mu).
    [[nodiscard]] Eigen::VectorXd action_distribution(StateId o) const override;

    // Adds an event without running EM.
    void record(StateId o, ActionId a, Feedback f);
    // EM from a random lambda until lambda stops changing or max_iterations;
    // returns the number of iterations. In the M-step ties keep the current
    // lambda(o) when it is among the best and are broken at random otherwise
    // (the Java re-drew every tie, so untried observations never settled).
    std::size_t run_em();

    [[nodiscard]] const std::vector<ActionId>& policy() const { return lambda_; }
    // Posterior means of mu+ and mu- under the current lambda.
    [[nodiscard]] double mu_plus_estimate() const { return mu_plus_; }
    [[nodiscard]] double mu_minus_estimate() const { return mu_minus_; }
    // E_w[ log( ((1-eps)mu+ + eps mu-) / (eps mu+ + (1-eps)mu-) ) ]: the
    // weight of one silent event in the M-step (positive: silence means right).
    [[nodiscard]] double silence_weight() const { return silence_weight_; }
    [[nodiscard]] std::size_t num_events() const { return num_events_; }
    // Forgets every event; lambda is redrawn.
    void reset();

private:
    void check(StateId o, ActionId a) const;
    // Grid weights for the current lambda; sets silence_weight_ and the mu estimates.
    void e_step();
    // The new lambda given silence_weight_.
    std::vector<ActionId> m_step();

    std::size_t num_actions_;
    IsablOptions options_;
    Rng rng_;

    // Per (o, a): rewards, punishments, silent events (windowed).
    Eigen::MatrixXd pos_;
    Eigen::MatrixXd neg_;
    Eigen::MatrixXd silent_;
    double total_pos_ = 0.0;
    double total_neg_ = 0.0;
    double total_silent_ = 0.0;
    std::size_t num_events_ = 0;
    struct Event {
        StateId o;
        ActionId a;
        Feedback f;
    };
    std::deque<Event> recent_; // only kept with a window

    // Grid terms, one entry per point (mu+_i, mu-_j).
    Eigen::ArrayXd log_not_mu_plus_;  // log(1 - mu+)
    Eigen::ArrayXd log_not_mu_minus_; // log(1 - mu-)
    Eigen::ArrayXd log_silent_right_; // log((1-eps)mu+ + eps mu-)
    Eigen::ArrayXd log_silent_wrong_; // log(eps mu+ + (1-eps)mu-)
    Eigen::ArrayXd mu_plus_grid_;
    Eigen::ArrayXd mu_minus_grid_;
    double log_odds_; // log((1-eps)/eps)

    std::vector<ActionId> lambda_;
    double silence_weight_ = 0.0;
    double mu_plus_ = 0.0;
    double mu_minus_ = 0.0;
};

} // namespace clicker::learner::bandit
