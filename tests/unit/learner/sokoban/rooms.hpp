#pragma once

// Layouts shared by the Sokoban tests.
namespace sokoban_rooms {

// A 3x3 room, goal in its bottom-right corner.
inline constexpr const char* small_room = "#####\n"
                                          "#...#\n"
                                          "#.B.#\n"
                                          "#..G#\n"
                                          "#####\n";

} // namespace sokoban_rooms
