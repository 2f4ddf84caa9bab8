#include "learner/planning/exact_task_policy.hpp"

#include "learner/cleanup/cleanup_world.hpp"

#include <bit>
#include <stdexcept>

namespace clicker::learner::planning {

namespace {

// An unbiased draw in [0, n) by rejection, written out rather than
// std::uniform_int_distribution so that a seed gives the same actions with
// every standard library.
std::uint64_t draw_below(Rng& rng, std::uint64_t n)
{
    const std::uint64_t limit = Rng::max() - (Rng::max() % n); // the largest multiple of n <= max
    std::uint64_t x = rng();
    while (x >= limit) {
        x = rng();
    }
    return x % n;
}

} // namespace

ExactTaskPolicy::ExactTaskPolicy(std::shared_ptr<const ExactPlanner> planner) : planner_(std::move(planner))
{
    if (!planner_) {
        throw std::invalid_argument("exact task policy: null planner");
    }
}

Eigen::VectorXd ExactTaskPolicy::distribution(StateId s)
{
    const unsigned mask = planner_->optimal_mask(s);
    const auto count = static_cast<double>(std::popcount(mask));
    Eigen::VectorXd p = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(cleanup::num_actions));
    for (ActionId a = 0; a < cleanup::num_actions; ++a) {
        if ((mask & (1U << a)) != 0) {
            p(static_cast<Eigen::Index>(a)) = 1.0 / count;
        }
    }
    return p;
}

bool ExactTaskPolicy::is_right(StateId s, ActionId a)
{
    if (a >= cleanup::num_actions) {
        throw std::invalid_argument("exact task policy: action id out of range");
    }
    return (planner_->optimal_mask(s) & (1U << a)) != 0;
}

ActionId ExactTaskPolicy::act(StateId s, Rng& rng)
{
    const unsigned mask = planner_->optimal_mask(s);
    const auto count = static_cast<std::uint64_t>(std::popcount(mask));
    if (count == 0) {
        throw std::logic_error("exact task policy: no applicable action"); // N, S, E, W always apply
    }
    std::uint64_t k = count == 1 ? 0 : draw_below(rng, count);
    for (ActionId a = 0; a < cleanup::num_actions; ++a) {
        if ((mask & (1U << a)) != 0 && k-- == 0) {
            return a;
        }
    }
    throw std::logic_error("exact task policy: unreachable");
}

} // namespace clicker::learner::planning
