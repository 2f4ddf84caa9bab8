#pragma once
// The one interface the server drives: pick an action, learn from the step's
// human input, and expose Pr(a = a* | s, F), from which LAMBDAS derives speed.

#include "learner/core/types.hpp"

#include <Eigen/Core>

namespace clicker::learner {

class Learner {
public:
    virtual ~Learner() = default;

    // The number of actions of the domain; distributions have this length.
    [[nodiscard]] virtual std::size_t num_actions() const = 0;

    // The action the agent takes in s (may draw from the learner's own Rng).
    virtual ActionId choose_action(StateId s) = 0;

    // Learn from one step: the transition the agent made and what the human gave.
    virtual void observe(const Transition& step, const HumanInput& input) = 0;

    // Pr(a = a* | s, F) for every action of the domain (0 for actions not
    // applicable in s); sums to 1.
    [[nodiscard]] virtual Eigen::VectorXd action_distribution(StateId s) const = 0;

protected:
    Learner() = default;
    Learner(const Learner&) = default;
    Learner& operator=(const Learner&) = default;
};

} // namespace clicker::learner
