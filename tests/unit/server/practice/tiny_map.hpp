#pragma once
// A map small enough to work out every answer by hand:
//
//   #####     x: 0..4, y: 0..3 (y grows south)
//   #.:G#     the box always starts on ':' (2,1); the goal G is (3,1)
//   #...#
//   #####
//
// Pushing the box east (from (1,1)) wins; pushing it west (from (3,1)) puts
// it in the corner (1,1), a loss; pushing it north or south hits a wall, so
// the box never leaves (2,1) while an episode is live. Every live state is
// "box at (2,1), agent on one of five cells", and from each cell there is
// exactly one shortest way to win (table below).

#include "learner/sokoban/layout.hpp"
#include "learner/sokoban/world.hpp"

#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace clicker::testing {

inline std::vector<std::string> tiny_map_rows() { return {"#####", "#.:G#", "#...#", "#####"}; }

inline std::shared_ptr<const learner::sokoban::World> tiny_world()
{
    std::string ascii;
    for (const auto& r : tiny_map_rows()) {
        ascii += r + "\n";
    }
    return std::make_shared<const learner::sokoban::World>(learner::sokoban::parse_layout(ascii));
}

using AgentCell = std::pair<int, int>;

// By hand: the moves from each agent cell that push the box onto the goal.
inline const std::map<AgentCell, std::vector<std::string>>& win_paths()
{
    static const std::map<AgentCell, std::vector<std::string>> paths{
        {{1, 1}, {"east"}},
        {{1, 2}, {"north", "east"}},
        {{2, 2}, {"west", "north", "east"}},
        {{3, 2}, {"west", "west", "north", "east"}},
        {{3, 1}, {"south", "west", "west", "north", "east"}},
    };
    return paths;
}

// By hand: the moves from each agent cell that push the box into the corner.
inline const std::map<AgentCell, std::vector<std::string>>& loss_paths()
{
    static const std::map<AgentCell, std::vector<std::string>> paths{
        {{3, 1}, {"west"}},
        {{3, 2}, {"north", "west"}},
        {{2, 2}, {"east", "north", "west"}},
        {{1, 2}, {"east", "east", "north", "west"}},
        {{1, 1}, {"south", "east", "east", "north", "west"}},
    };
    return paths;
}

} // namespace clicker::testing
