#pragma once
// Every state reachable from a start configuration, enumerated once by BFS
// so that planners and learners can work on dense StateIds. A planning
// state is the agent's cell plus every block's cell: the facing direction
// changes nothing in the dynamics, so it is not part of the id (the 2015
// planner's cache ignored it too).
//
// Memory per state: an 8-byte packed key, 5 successor ids (N, S, E, W,
// pull; noop is implicit) of 4 bytes, and an open-addressing index of 4-byte
// ids kept at most half full, i.e. 28 bytes plus 8 to 16 bytes of index.

#include "learner/cleanup/cleanup_world.hpp"
#include "learner/core/types.hpp"

#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

namespace clicker::learner::cleanup {

class StateSpace {
public:
    // The successor of an action that is not applicable.
    static constexpr StateId none = std::numeric_limits<StateId>::max();

    // BFS from the layout's start (which gets id 0) over every applicable
    // action. Throws std::invalid_argument if the objects' cells cannot be
    // packed into 64 bits or the space exceeds 2^32 - 2 states.
    explicit StateSpace(CleanupWorld world);
    StateSpace(CleanupWorld world, const Positions& start);

    [[nodiscard]] const CleanupWorld& world() const noexcept { return world_; }
    [[nodiscard]] std::size_t size() const noexcept { return keys_.size(); }
    [[nodiscard]] StateId start() const noexcept { return 0; }

    // The id of p's agent and block cells (direction ignored), or nullopt if
    // p is not reachable from the start.
    [[nodiscard]] std::optional<StateId> find(const Positions& p) const;
    // The cells of s; direction is reported as south (it is not stored).
    // Returned by value: states are stored packed, not as Positions.
    [[nodiscard]] Positions positions(StateId s) const;
    // The same into an existing Positions, reusing its block vectors.
    void positions_into(StateId s, Positions& out) const;

    // Successor of s under a, or `none` if a is not applicable in s.
    [[nodiscard]] StateId next(StateId s, ActionId a) const;
    [[nodiscard]] bool applicable(StateId s, ActionId a) const { return next(s, a) != none; }
    // Bit a set iff action a is applicable in s.
    [[nodiscard]] std::uint8_t applicable_mask(StateId s) const;
    [[nodiscard]] std::size_t num_applicable(StateId s) const;
    [[nodiscard]] std::vector<ActionId> applicable_actions(StateId s) const;

    // Heap bytes held by the tables (keys, successors, index).
    [[nodiscard]] std::size_t memory_bytes() const noexcept;

private:
    static constexpr std::uint32_t no_id = std::numeric_limits<std::uint32_t>::max();
    static constexpr std::size_t stored_actions = 5; // N, S, E, W, pull

    [[nodiscard]] std::uint64_t pack(int ax, int ay, const std::vector<int>& bx, const std::vector<int>& by) const;
    void unpack(std::uint64_t key, int& ax, int& ay, std::vector<int>& bx, std::vector<int>& by) const;
    [[nodiscard]] std::uint32_t lookup(std::uint64_t key) const noexcept;
    std::uint32_t insert(std::uint64_t key); // returns the id (new or existing)
    void grow_index();
    void check_state(StateId s) const;
    void build(const Positions& start);

    CleanupWorld world_;
    unsigned bits_per_cell_ = 0;
    std::vector<std::uint64_t> keys_;       // by id
    std::vector<std::uint32_t> successors_; // id * 5 + action
    std::vector<std::uint32_t> index_;      // open addressing, holds ids; size is a power of two
};

} // namespace clicker::learner::cleanup
