#include "learner/sokoban/solver.hpp"

#include <deque>
#include <stdexcept>

namespace clicker::learner::sokoban {

std::vector<int> moves_to_goal(const std::vector<std::array<StateId, 4>>& next,
                               const std::vector<bool>& goal)
{
    const std::size_t n = next.size();
    if (goal.size() != n)
        throw std::invalid_argument("moves_to_goal: next and goal differ in size");
    // Predecessor lists: edges are walked backwards from the goal states.
    std::vector<std::vector<StateId>> previous(n);
    for (StateId s = 0; s < n; ++s) {
        if (goal[s])
            continue;
        for (const StateId t : next[s]) {
            if (t >= n)
                throw std::invalid_argument("moves_to_goal: successor out of range");
            previous[t].push_back(s);
        }
    }
    std::vector<int> distance(n, unreachable);
    std::deque<StateId> frontier;
    for (StateId s = 0; s < n; ++s) {
        if (goal[s]) {
            distance[s] = 0;
            frontier.push_back(s);
        }
    }
    while (!frontier.empty()) {
        const StateId t = frontier.front();
        frontier.pop_front();
        for (const StateId s : previous[t]) {
            if (distance[s] == unreachable) {
                distance[s] = distance[t] + 1;
                frontier.push_back(s);
            }
        }
    }
    return distance;
}

} // namespace clicker::learner::sokoban
