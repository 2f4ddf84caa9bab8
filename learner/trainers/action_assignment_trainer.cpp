#include "learner/trainers/action_assignment_trainer.hpp"

#include <random>
#include <stdexcept>
#include <utility>
#include <vector>

namespace clicker::learner::trainers {

namespace {
bool is_rate(double x) { return x >= 0.0 && x <= 1.0; }
} // namespace

ActionAssignmentTrainer::ActionAssignmentTrainer(RightActionTest is_right, std::size_t num_actions,
                                                 double error_rate, double silence, Rng rng)
    : is_right_(std::move(is_right)), num_actions_(num_actions), error_rate_(error_rate), silence_(silence),
      rng_(std::move(rng))
{
    if (!is_right_) {
        throw std::invalid_argument("ActionAssignmentTrainer needs a right-action test");
    }
    if (num_actions_ == 0) {
        throw std::invalid_argument("ActionAssignmentTrainer needs at least one action");
    }
    if (!is_rate(error_rate_) || !is_rate(silence_)) {
        throw std::invalid_argument("ActionAssignmentTrainer rates must lie in [0, 1]");
    }
}

std::optional<ActionId> ActionAssignmentTrainer::suggest(StateId s)
{
    std::uniform_real_distribution<double> u(0.0, 1.0);
    if (u(rng_) < silence_) {
        return std::nullopt;
    }
    std::vector<ActionId> right;
    std::vector<ActionId> wrong;
    for (ActionId a = 0; a < num_actions_; ++a) {
        (is_right_(s, a) ? right : wrong).push_back(a);
    }
    const bool err = u(rng_) < error_rate_;
    const std::vector<ActionId>& pool = (err && !wrong.empty()) ? wrong : right;
    if (pool.empty()) {
        throw std::invalid_argument("ActionAssignmentTrainer: the state has no right action to suggest");
    }
    std::uniform_int_distribution<std::size_t> pick(0, pool.size() - 1);
    return pool[pick(rng_)];
}

} // namespace clicker::learner::trainers
