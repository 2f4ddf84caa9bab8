#pragma once
// Tabular Q-learning shaped by a human, as Raza et al. specify it
// (shared/seeds/002, Eq. 3 and Algorithms 1-2, parameters of section 7.4):
//
//   Q(s,a) <- Q(s,a) + alpha (R(s,a,s') + H(s,a,s') + gamma max_a' Q(s',a') - Q(s,a))
//
// with H from the participant:
// - SfRA (reward assignment): H = +1 for a reward press, -1 for a punish
//   press, 0 without input (section 4: "a positive reward was 1, and a
//   negative reward was -1").
// - SfAA (action assignment): H = Omega = +1 if the suggested action equals
//   the agent's action, -1 if it differs, 0 without a suggestion (Eq. 6).
// Each mode reads only its own channel of HumanInput.
//
// Action choice (Algorithms 1-2): a uniformly random action in a state never
// visited before, else epsilon-greedy (a uniformly random action with
// probability epsilon, else a greedy one, ties broken uniformly).
//
// Where the paper is silent we chose:
// - Q starts at 0; a state counts as visited once a step from it has been
//   observed (so the first choice in a state is random).
// - max_a' runs over the actions applicable in s' (Sokoban's terminal states
//   have only "exit"), and is 0 on a terminal transition (the exit ends the
//   episode). The exit step is updated like any other, so a participant's
//   input on it counts with the same formula.
// - The random action of epsilon-greedy may be the greedy one.

#include "learner/core/learner.hpp"
#include "learner/core/types.hpp"
#include "learner/shaping/action_table.hpp"

#include <Eigen/Core>

#include <vector>

namespace clicker::learner::shaping {

enum class Mode { sfra, sfaa };

struct QShapingConfig {
    Mode mode = Mode::sfra;
    double alpha = 0.1;   // learning rate
    double gamma = 0.9;   // discount
    double epsilon = 0.5; // exploration of the epsilon-greedy policy
};

class QShaping final : public Learner {
public:
    // Throws std::invalid_argument for alpha, gamma or epsilon outside [0, 1].
    QShaping(ActionTable actions, QShapingConfig config, Rng rng);

    [[nodiscard]] std::size_t num_actions() const override { return actions_.num_actions(); }
    ActionId choose_action(StateId s) override;
    void observe(const Transition& step, const HumanInput& input) override;
    // The probability that choose_action picks each action: uniform over
    // the applicable actions in a never-visited state, else
    // epsilon / |A(s)| + (1 - epsilon) / |argmax| on the greedy actions and
    // epsilon / |A(s)| on the others (0 off A(s)).
    [[nodiscard]] Eigen::VectorXd action_distribution(StateId s) const override;

    // H (SfRA) or Omega (SfAA) for the step, by the mode.
    [[nodiscard]] double shaping_reward(const Transition& step, const HumanInput& input) const;

    // Throws std::invalid_argument out of range.
    [[nodiscard]] double q(StateId s, ActionId a) const;
    [[nodiscard]] const Eigen::MatrixXd& q_table() const { return q_; }
    [[nodiscard]] bool visited(StateId s) const;
    [[nodiscard]] const QShapingConfig& config() const { return config_; }
    [[nodiscard]] const ActionTable& actions() const { return actions_; }

private:
    ActionTable actions_;
    QShapingConfig config_;
    Rng rng_;
    Eigen::MatrixXd q_;
    std::vector<bool> visited_;
};

} // namespace clicker::learner::shaping
