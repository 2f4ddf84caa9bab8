#pragma once
// Loftin et al.'s chase task (RO-MAN 2014, AAAI 2014) as a contextual
// bandit: an object arrives at one of three points on one of the four edges
// of the field, the agent runs toward one edge, and the object is chased
// away when the agent runs toward the edge it arrives from. The next
// arrival is drawn uniformly at random, whatever the agent did.
//
// Observation o = 3 * edge + point, edges in the order north, south, east,
// west (0..3), point 0..2 along the edge; action a = run toward edge a.
// With this numbering the trained target {0,0,0,1,1,1,2,2,2,3,3,3} of the
// authors' analysis code is "chase the object away".

#include "learner/core/types.hpp"

#include <cstddef>
#include <vector>

namespace clicker::learner::chase {

enum class Edge : std::size_t { north = 0, south = 1, east = 2, west = 3 };

inline constexpr std::size_t num_edges = 4;
inline constexpr std::size_t points_per_edge = 3;
inline constexpr std::size_t num_observations = num_edges * points_per_edge; // 12
inline constexpr std::size_t num_actions = num_edges;                         // 4

// Throws std::invalid_argument for point >= points_per_edge.
[[nodiscard]] StateId observation(Edge arrival, std::size_t point);
// Throw std::invalid_argument for o >= num_observations (or a >= num_actions).
[[nodiscard]] Edge arrival_edge(StateId o);
[[nodiscard]] std::size_t arrival_point(StateId o);
[[nodiscard]] Edge action_edge(ActionId a);
[[nodiscard]] ActionId action_toward(Edge e);

// The agent runs toward the edge the object comes from.
[[nodiscard]] bool chases_away(StateId o, ActionId a);

// {0,0,0,1,1,1,2,2,2,3,3,3}: the action the trainers were asked to teach.
[[nodiscard]] std::vector<ActionId> target_policy();

// The running task: the current arrival and the uniform draw of the next.
class ChaseTask {
public:
    explicit ChaseTask(Rng rng);

    [[nodiscard]] StateId current() const { return current_; }
    // Acts in the current observation; returns the transition (reward 0,
    // never terminal) and moves to a new uniformly drawn arrival.
    Transition step(ActionId a);
    // Whether a is the target action in o.
    [[nodiscard]] static bool is_right(StateId o, ActionId a) { return chases_away(o, a); }

private:
    StateId draw();

    Rng rng_;
    StateId current_;
};

} // namespace clicker::learner::chase
