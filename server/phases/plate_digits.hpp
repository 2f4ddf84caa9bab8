#pragma once
// The digits a colour plate shows, as a 5 x 7 bitmap font placed in the
// middle of the plate's 1000 x 1000 units (the figure is 620 units tall, as
// the page's former canvas text was). The server lays the dots out from it
// (colour_plates.cpp), so the page gets dots and colours but never the digit.

namespace clicker::phases {

inline constexpr double plate_units = 1000.0;

// True when (x, y), in plate units, falls on the stroke of `digit` (1-9).
[[nodiscard]] bool on_digit(int digit, double x, double y);

} // namespace clicker::phases
