#include "learner/chase/chase_task.hpp"

#include <random>
#include <stdexcept>
#include <utility>

namespace clicker::learner::chase {

namespace {
void check_observation(StateId o)
{
    if (o >= num_observations) {
        throw std::invalid_argument("chase observation out of range");
    }
}
void check_action(ActionId a)
{
    if (a >= num_actions) {
        throw std::invalid_argument("chase action out of range");
    }
}
} // namespace

StateId observation(Edge arrival, std::size_t point)
{
    if (point >= points_per_edge || static_cast<std::size_t>(arrival) >= num_edges) {
        throw std::invalid_argument("chase arrival point out of range");
    }
    return static_cast<std::size_t>(arrival) * points_per_edge + point;
}

Edge arrival_edge(StateId o)
{
    check_observation(o);
    return static_cast<Edge>(o / points_per_edge);
}

std::size_t arrival_point(StateId o)
{
    check_observation(o);
    return o % points_per_edge;
}

Edge action_edge(ActionId a)
{
    check_action(a);
    return static_cast<Edge>(a);
}

ActionId action_toward(Edge e)
{
    const auto a = static_cast<ActionId>(e);
    check_action(a);
    return a;
}

bool chases_away(StateId o, ActionId a)
{
    return action_edge(a) == arrival_edge(o);
}

std::vector<ActionId> target_policy()
{
    std::vector<ActionId> lambda(num_observations);
    for (StateId o = 0; o < num_observations; ++o) {
        lambda[o] = action_toward(arrival_edge(o));
    }
    return lambda;
}

ChaseTask::ChaseTask(Rng rng) : rng_(std::move(rng)), current_(draw()) {}

StateId ChaseTask::draw()
{
    std::uniform_int_distribution<StateId> pick(0, num_observations - 1);
    return pick(rng_);
}

Transition ChaseTask::step(ActionId a)
{
    check_action(a);
    Transition t;
    t.state = current_;
    t.action = a;
    current_ = draw();
    t.next_state = current_;
    return t;
}

} // namespace clicker::learner::chase
