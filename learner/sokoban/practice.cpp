#include "learner/sokoban/practice.hpp"

#include <random>

namespace clicker::learner::sokoban {

std::vector<PracticeStep> practice_sequence(const World& world, Rng& rng, std::size_t length)
{
    std::vector<PracticeStep> steps;
    steps.reserve(length);
    std::uniform_int_distribution<ActionId> pick_move(0, 3);
    StateId s = world.sample_start(rng);
    while (world.is_terminal(s))
        s = world.sample_start(rng);
    while (steps.size() < length) {
        const ActionId a = pick_move(rng);
        const StateId next = world.move(s, a);
        steps.push_back(PracticeStep{s, a, next});
        s = next;
        while (world.is_terminal(s))
            s = world.sample_start(rng);
    }
    return steps;
}

} // namespace clicker::learner::sokoban
