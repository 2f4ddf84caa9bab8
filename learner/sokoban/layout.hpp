#pragma once
// A single-box Sokoban map as plain data, loaded from ASCII. Cells are
// (x, y) with x growing east and y growing south: row 0 is the first line of
// the map, as it is drawn.

#include <optional>
#include <string_view>
#include <vector>

namespace clicker::learner::sokoban {

struct Cell {
    int x = 0;
    int y = 0;

    friend bool operator==(const Cell&, const Cell&) = default;
};

struct Layout {
    int width = 0;
    int height = 0;
    std::vector<bool> walls; // row-major, width * height
    Cell goal;
    // Where a sampled episode may put the box (the cells drawn ':').
    std::vector<Cell> box_starts;
    // A fixed start, when the map draws one ('B' and 'A').
    std::optional<Cell> box;
    std::optional<Cell> agent;

    // Cells outside the map count as walls, so a map needs no border.
    [[nodiscard]] bool is_wall(Cell c) const;
};

// Legend: '#' wall, '.' free, 'G' goal (free), ':' free cell where the box
// may start, 'B' box (free), 'A' agent (free). Lines are separated by '\n'
// and must have equal length; blank lines before and after the map are
// ignored. Exactly one 'G', at most one 'B' and one 'A'. Throws
// std::invalid_argument otherwise.
[[nodiscard]] Layout parse_layout(std::string_view ascii);

} // namespace clicker::learner::sokoban
