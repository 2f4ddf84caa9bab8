#include "server/metrics/strategy_estimate.hpp"

#include "learner/trainers/trainer_population.hpp"

namespace clicker::metrics {

StrategyEstimate estimate_strategy(const std::vector<JudgedStep>& steps)
{
    StrategyEstimate e;
    std::size_t silent_correct = 0;
    std::size_t silent_incorrect = 0;
    std::size_t wrong_feedback = 0;
    for (const JudgedStep& s : steps) {
        (s.action_correct ? e.correct_actions : e.incorrect_actions) += 1;
        if (s.feedback == 0) {
            (s.action_correct ? silent_correct : silent_incorrect) += 1;
            continue;
        }
        ++e.explicit_feedback;
        if ((s.feedback > 0) != s.action_correct) {
            ++wrong_feedback;
        }
    }
    if (e.correct_actions > 0) {
        e.mu_plus = static_cast<double>(silent_correct) / static_cast<double>(e.correct_actions);
    }
    if (e.incorrect_actions > 0) {
        e.mu_minus = static_cast<double>(silent_incorrect) / static_cast<double>(e.incorrect_actions);
    }
    if (e.explicit_feedback > 0) {
        e.error = static_cast<double>(wrong_feedback) / static_cast<double>(e.explicit_feedback);
    }
    if (e.mu_plus && e.mu_minus) {
        e.strategy = learner::trainers::strategy_class(*e.mu_plus, *e.mu_minus); // the rule the simulated trainers are drawn by
    }
    return e;
}

StrategySwitch strategy_switch(const std::vector<JudgedStep>& steps)
{
    const auto half = steps.begin() + static_cast<std::ptrdiff_t>(steps.size() / 2);
    return StrategySwitch{estimate_strategy({steps.begin(), half}), estimate_strategy({half, steps.end()})};
}

} // namespace clicker::metrics
