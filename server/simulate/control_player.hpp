#pragma once
// How a simulated participant plays Raza et al.'s direct-control practice
// ("win the game two times as well as lose the game two times"): to win, a
// move that starts a shortest box path to the goal (World::optimal_actions,
// the planner the server scores with); to lose, the first move of a
// shortest sequence into a deadlock, found by a breadth-first search over
// the maze's push dynamics that never passes through a won state.

#include "learner/core/types.hpp"
#include "learner/sokoban/world.hpp"

#include <optional>

namespace clicker::simulate {

// One of the four moves (ids 0-3) from the live state s, ties broken at
// random; nullopt if s is terminal, or (to lose) no deadlock can be reached
// from s without winning first.
[[nodiscard]] std::optional<learner::ActionId> move_to_win(const learner::sokoban::World& world, learner::StateId s,
                                                           learner::Rng& rng);
[[nodiscard]] std::optional<learner::ActionId> move_to_lose(const learner::sokoban::World& world, learner::StateId s,
                                                            learner::Rng& rng);

} // namespace clicker::simulate
