#include "learner/sokoban/scoring.hpp"

#include <stdexcept>

namespace clicker::learner::sokoban {

bool feedback_correct(const World& world, StateId s, ActionId taken, Feedback f)
{
    if (f == Feedback::none)
        throw std::invalid_argument("feedback_correct: no feedback to score");
    return world.is_optimal(s, taken) == (f == Feedback::reward);
}

bool suggestion_correct(const World& world, StateId s, ActionId suggested)
{
    return world.is_optimal(s, suggested);
}

} // namespace clicker::learner::sokoban
