#pragma once
// Loftin et al.'s generative trainer (rtloftin/SABL TestProtocolGamma):
// judge the action (right or wrong), misjudge with probability epsilon, then
// stay silent with probability mu+ (judged right) or mu- (judged wrong),
// otherwise reward or punish. A press comes with a response delay, and the
// strategy may switch on a schedule (trainers drift, Loftin et al. 2014).

#include "learner/core/feedback_model.hpp"
#include "learner/core/types.hpp"
#include "learner/trainers/response_delay.hpp"
#include "learner/trainers/right_actions.hpp"

#include <optional>
#include <vector>

namespace clicker::learner::trainers {

// From response number `step` on (0-based), the trainer uses `strategy`.
struct StrategySwitch {
    std::size_t step = 0;
    FeedbackStrategy strategy;
};

struct TrainerResponse {
    Feedback feedback = Feedback::none;
    bool judged_right = false;   // the trainer's (possibly mistaken) judgement
    std::optional<double> delay; // seconds after the action; only for a press
};

class LoftinTrainer {
public:
    // Throws std::invalid_argument for an empty test, an invalid strategy, or
    // a schedule whose steps are not strictly increasing.
    LoftinTrainer(RightActionTest is_right, FeedbackStrategy strategy, ResponseDelay delay, Rng rng,
                  std::vector<StrategySwitch> schedule = {});

    // The feedback for action a in s; counts as one response.
    // `feedback_factor` scales the chance of pressing at all (1 - mu): the
    // trainer's speed dependence (TrainerProfile::speed); 1 leaves mu as is.
    TrainerResponse respond(StateId s, ActionId a, double feedback_factor = 1.0);

    // The strategy the next response will use.
    [[nodiscard]] const FeedbackStrategy& strategy() const;
    [[nodiscard]] std::size_t responses() const { return responses_; }

private:
    RightActionTest is_right_;
    FeedbackStrategy initial_;
    ResponseDelay delay_;
    Rng rng_;
    std::vector<StrategySwitch> schedule_;
    std::size_t responses_ = 0;
};

} // namespace clicker::learner::trainers
