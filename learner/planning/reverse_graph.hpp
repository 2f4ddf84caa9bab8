#pragma once
// The planning edges of a StateSpace turned around (s' -> every s with an
// action leading to s'), built once per environment and shared by the exact
// planners of all its tasks. noop is excluded: the planner has no noop.

#include "learner/cleanup/state_space.hpp"
#include "learner/core/types.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace clicker::learner::planning {

class ReverseGraph {
public:
    explicit ReverseGraph(const cleanup::StateSpace& space);

    [[nodiscard]] std::size_t num_states() const noexcept { return offsets_.size() - 1; }
    // Every s with next(s, a) == target for some planning action a != noop,
    // self-loops (blocked moves) left out; a state appears once per edge.
    [[nodiscard]] std::span<const std::uint32_t> predecessors(StateId target) const;
    [[nodiscard]] std::size_t memory_bytes() const noexcept;

private:
    std::vector<std::uint32_t> offsets_; // CSR: num_states + 1
    std::vector<std::uint32_t> sources_;
};

} // namespace clicker::learner::planning
