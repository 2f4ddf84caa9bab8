#include "learner/sokoban/raza_layout.hpp"

namespace clicker::learner::sokoban {

std::string_view raza_layout_ascii()
{
    return "#######\n"
           "#....##\n"
           "#.:::.#\n"
           "#.:::.#\n"
           "#.:::.#\n"
           "#...#G#\n"
           "#######\n";
}

Layout raza_layout()
{
    return parse_layout(raza_layout_ascii());
}

} // namespace clicker::learner::sokoban
