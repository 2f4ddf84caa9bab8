#include "server/phases/plate_digits.hpp"

#include <array>
#include <cmath>

namespace clicker::phases {

namespace {

constexpr int columns = 5;
constexpr int rows = 7;
constexpr double cell = 620.0 / rows;
constexpr double left = (plate_units - columns * cell) / 2.0;
constexpr double top = (plate_units - rows * cell) / 2.0 + 30.0;

using Glyph = std::array<const char*, rows>;

// Index 0 is unused; '#' is stroke.
constexpr std::array<Glyph, 10> glyphs{{
    {".....", ".....", ".....", ".....", ".....", ".....", "....."},
    {"..#..", ".##..", "..#..", "..#..", "..#..", "..#..", ".###."},
    {".###.", "#...#", "....#", "...#.", "..#..", ".#...", "#####"},
    {"#####", "...#.", "..#..", "...#.", "....#", "#...#", ".###."},
    {"...#.", "..##.", ".#.#.", "#..#.", "#####", "...#.", "...#."},
    {"#####", "#....", "####.", "....#", "....#", "#...#", ".###."},
    {"..##.", ".#...", "#....", "####.", "#...#", "#...#", ".###."},
    {"#####", "....#", "...#.", "..#..", ".#...", ".#...", ".#..."},
    {".###.", "#...#", "#...#", ".###.", "#...#", "#...#", ".###."},
    {".###.", "#...#", "#...#", ".####", "....#", "...#.", ".##.."},
}};

} // namespace

bool on_digit(int digit, double x, double y)
{
    if (digit < 1 || digit > 9) {
        return false;
    }
    const double column = std::floor((x - left) / cell);
    const double row = std::floor((y - top) / cell);
    if (column < 0 || column >= columns || row < 0 || row >= rows) {
        return false;
    }
    return glyphs[static_cast<std::size_t>(digit)][static_cast<std::size_t>(row)][static_cast<std::size_t>(column)] == '#';
}

} // namespace clicker::phases
