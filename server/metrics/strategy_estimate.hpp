#pragma once
// Loftin et al. 2014, section V: a training session's strategy from its
// steps. mu+ is the fraction of correct actions that got no explicit
// feedback, mu- the fraction of incorrect actions that got none; the session
// is R+ when mu+ < 1/2 (else R-) and P+ when mu- < 1/2 (else P-). The
// trainer error epsilon can only be seen where feedback was given: the
// fraction of explicit feedback that contradicts the action's correctness
// (a punishment of a correct action or a reward of an incorrect one).

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace clicker::metrics {

struct JudgedStep {
    bool action_correct = false; // the action is optimal for the target task in its state
    int feedback = 0;            // the credited feedback: +1 reward, -1 punishment, 0 none
};

struct StrategyEstimate {
    std::size_t correct_actions = 0;
    std::size_t incorrect_actions = 0;
    std::size_t explicit_feedback = 0;
    std::optional<double> mu_plus;  // empty when there was no correct action
    std::optional<double> mu_minus; // empty when there was no incorrect action
    std::optional<double> error;    // empty when no explicit feedback was given
    // "R+/P+", "R+/P-", "R-/P+" or "R-/P-"; empty when mu+ or mu- is undefined.
    std::string strategy;
};

[[nodiscard]] StrategyEstimate estimate_strategy(const std::vector<JudgedStep>& steps);

// Table II's "beginning" and "ending" strategy: the estimate over the first
// half of the steps and over the second half (the middle step of an odd
// count goes to the second half).
struct StrategySwitch {
    StrategyEstimate begin;
    StrategyEstimate end;
};
[[nodiscard]] StrategySwitch strategy_switch(const std::vector<JudgedStep>& steps);

} // namespace clicker::metrics
