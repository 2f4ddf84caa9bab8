#include "learner/trainers/loftin_trainer.hpp"

#include <random>
#include <stdexcept>
#include <utility>

namespace clicker::learner::trainers {

LoftinTrainer::LoftinTrainer(RightActionTest is_right, FeedbackStrategy strategy, ResponseDelay delay, Rng rng,
                             std::vector<StrategySwitch> schedule)
    : is_right_(std::move(is_right)), initial_(std::move(strategy)), delay_(delay), rng_(std::move(rng)),
      schedule_(std::move(schedule))
{
    if (!is_right_) {
        throw std::invalid_argument("LoftinTrainer needs a right-action test");
    }
    validate(initial_);
    for (std::size_t i = 0; i < schedule_.size(); ++i) {
        validate(schedule_[i].strategy);
        if (i > 0 && schedule_[i].step <= schedule_[i - 1].step) {
            throw std::invalid_argument("LoftinTrainer strategy switches must have increasing steps");
        }
    }
}

const FeedbackStrategy& LoftinTrainer::strategy() const
{
    const FeedbackStrategy* current = &initial_;
    for (const auto& sw : schedule_) {
        if (sw.step <= responses_) {
            current = &sw.strategy;
        }
    }
    return *current;
}

TrainerResponse LoftinTrainer::respond(StateId s, ActionId a, double feedback_factor)
{
    const FeedbackStrategy& k = strategy();
    std::uniform_real_distribution<double> u(0.0, 1.0);
    TrainerResponse r;
    // The draws follow the Java generator: error first, then silence.
    r.judged_right = is_right_(s, a);
    if (u(rng_) < k.epsilon) {
        r.judged_right = !r.judged_right;
    }
    const double mu = r.judged_right ? k.mu_plus : k.mu_minus;
    const double silent = feedback_factor == 1.0 ? mu : 1.0 - (1.0 - mu) * feedback_factor;
    if (u(rng_) >= silent) {
        r.feedback = r.judged_right ? Feedback::reward : Feedback::punish;
        r.delay = delay_.sample(rng_);
    }
    ++responses_;
    return r;
}

} // namespace clicker::learner::trainers
