#pragma once
// Tabular COACH (MacGlashan et al.; learner-algorithms.md 3.4, BURLAP's
// CoachActor with a DiffBoltzmann3 policy): the policy is a softmax over
// theta[s, .] (over the applicable actions of s), and the participant's
// feedback f_t in {+1, -1, 0} drives an actor update through an
// eligibility trace over the whole table:
//
//   e <- lambda e + grad log pi(a_{t-d} | s_{t-d})   (row s_{t-d}: 1[b = a] - pi(b | s))
//   theta <- theta + alpha f_t e
//
// The decayed trace is written back (BURLAP's CumulativeParametricControlTrace
// computes lambda*e but never stores it, so its traces never decay; that bug
// is not copied). As in the code, the gradient is taken with the current
// theta when step t - d is added to the trace, the trace is updated on every
// step (f_t = 0 included), and the first d steps of an episode, which have
// no step d earlier, update nothing. Unlike the code (whose queue survives
// the episode), a terminal step clears the trace and the delay queue.
// d counts steps exactly: d = 0 pairs f_t with a_t (BURLAP's delay field is
// off by one: its d pairs f_t with a_{t-d+1}).

#include "learner/core/learner.hpp"
#include "learner/core/types.hpp"
#include "learner/shaping/action_table.hpp"

#include <Eigen/Core>

#include <deque>
#include <utility>

namespace clicker::learner::baselines {

// Defaults are BURLAP's cliff-world simulation (lambda 0, d 0, alpha 0.05);
// its TurtleBot study used lambda 0.95, d 6, alpha 0.1.
struct CoachConfig {
    double alpha = 0.05;
    double lambda = 0.0;
    std::size_t delay = 0; // steps between an action and the feedback about it
};

class Coach final : public Learner {
public:
    // Throws std::invalid_argument for alpha <= 0 or lambda outside [0, 1].
    Coach(shaping::ActionTable actions, CoachConfig config, Rng rng);

    [[nodiscard]] std::size_t num_actions() const override { return actions_.num_actions(); }
    // A draw from pi(. | s).
    ActionId choose_action(StateId s) override;
    // Reads input.feedback only (+1 reward, -1 punish, 0 none).
    void observe(const Transition& step, const HumanInput& input) override;
    // pi(. | s): the softmax of theta[s, .] over the applicable actions.
    [[nodiscard]] Eigen::VectorXd action_distribution(StateId s) const override;

    // Clears the trace and the delay queue (what a terminal step does), for a
    // session that ends an episode without one.
    void end_episode();

    [[nodiscard]] const Eigen::MatrixXd& theta() const { return theta_; }
    [[nodiscard]] const Eigen::MatrixXd& trace() const { return trace_; }
    [[nodiscard]] const CoachConfig& config() const { return config_; }

private:
    shaping::ActionTable actions_;
    CoachConfig config_;
    Rng rng_;
    Eigen::MatrixXd theta_;
    Eigen::MatrixXd trace_;
    std::deque<std::pair<StateId, ActionId>> queue_;
};

} // namespace clicker::learner::baselines
