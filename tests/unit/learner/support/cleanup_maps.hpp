#pragma once
// Shared by the Cleanup-world and planner tests: short action names and the
// 2015 "Move to the blue room" map drawn as ASCII (see learner/cleanup/ascii_map.hpp).

#include "learner/cleanup/cleanup_world.hpp"

#include <string>
#include <vector>

namespace clicker::learner::testing {

inline constexpr ActionId N = cleanup::id(cleanup::Action::north);
inline constexpr ActionId S = cleanup::id(cleanup::Action::south);
inline constexpr ActionId E = cleanup::id(cleanup::Action::east);
inline constexpr ActionId W = cleanup::id(cleanup::Action::west);
inline constexpr ActionId P = cleanup::id(cleanup::Action::pull);
inline constexpr ActionId X = cleanup::id(cleanup::Action::noop);

// "Move to the blue room" of 2015: green room0, blue room1, red room2.
inline const std::vector<std::string> blue_room_map{
    "#########", // 8
    "#ggg#bbb#", // 7
    "#ggg#bbb#", // 6
    "#ggg#bbb#", // 5
    "##+###+##", // 4
    "#rrrrrrr#", // 3
    "#rrrArrr#", // 2
    "#rrrrrrr#", // 1
    "#########", // 0
};

} // namespace clicker::learner::testing
