#pragma once
// The Cleanup home world (BURLAP's "Sokoban2") as plain data: rooms, doors,
// blocks and the agent, in the coordinates of the 2015 study (x grows east,
// y grows north; rectangles are inclusive cell ranges).

#include <string>
#include <vector>

namespace clicker::learner::cleanup {

enum class Direction { north, south, east, west };

struct Rect {
    int left = 0;
    int right = 0;
    int bottom = 0;
    int top = 0;
};

struct Room {
    std::string name;
    std::string color;
    Rect bounds; // border cells are walls, "in the room" is strictly inside
};

struct Door {
    std::string name;
    Rect bounds; // a border cell inside a door rectangle is passable
};

struct Block {
    std::string name;
    std::string color;
    std::string shape;
    int x = 0;
    int y = 0;
};

struct Agent {
    std::string name = "agent0";
    int x = 0;
    int y = 0;
    Direction direction = Direction::south;
};

// The static part of an environment (rooms and doors never move) plus its
// start configuration.
struct Layout {
    std::vector<Room> rooms; // object order matters: walls come from the first room containing the agent
    std::vector<Door> doors;
    std::vector<Block> blocks; // start positions
    Agent agent;               // start position
    int width = 0;
    int height = 0;
};

// The moving part: what changes from step to step.
struct Positions {
    int agent_x = 0;
    int agent_y = 0;
    Direction direction = Direction::south;
    std::vector<int> block_x;
    std::vector<int> block_y;

    friend bool operator==(const Positions&, const Positions&) = default;
};

} // namespace clicker::learner::cleanup
