#pragma once
// Choosing a participant's design cell at consent. Balanced: the least-filled
// cell, where a cell's fill is its completed plus still-active participants
// (excluded, screened-out, declined and abandoned ones do not count); ties go
// to a seeded draw among the least-filled. Random: a seeded uniform draw.

#include <cstdint>
#include <vector>

namespace clicker::flow {

[[nodiscard]] int choose_cell(const std::vector<int>& fill, bool balanced, std::uint64_t seed);

} // namespace clicker::flow
