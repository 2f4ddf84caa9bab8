#pragma once
// The Cleanup world's dynamics, reproducing BURLAP's Sokoban2Domain (with
// pull) as the 2015 study ran it, quirks included, so that every logged
// transition of the study replays exactly:
//  * walls come only from the border of the FIRST room (object order) whose
//    closed rectangle holds the agent; a border cell is a wall unless some
//    door rectangle holds it;
//  * the same room's walls are tested for the cell a pushed block moves into;
//  * a push needs that cell free of walls and blocks, else nothing moves;
//  * pull needs an adjacent block (tested N, S, E, W) with a wall or a block
//    right behind it, swaps agent and block, and the agent then faces the
//    block (it faces the opposite way it moved);
//  * a blocked move still turns the agent; noop changes nothing.
// One addition BURLAP lacks: nothing moves off the grid (BURLAP would walk
// through a door on an outer border or crash when no room holds the agent;
// neither happens in the study layouts, whose outer borders are closed).

#include "learner/cleanup/layout.hpp"
#include "learner/core/types.hpp"

#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

namespace clicker::learner::cleanup {

// Action ids in BURLAP's successor order (the A* of 2015 expands in this
// order, so the numbering is part of the replay contract).
enum class Action : ActionId { north = 0, south = 1, east = 2, west = 3, pull = 4, noop = 5 };
inline constexpr std::size_t num_actions = 6;

[[nodiscard]] constexpr ActionId id(Action a) noexcept { return static_cast<ActionId>(a); }

// "north", "south", "east", "west", "pull", "noop"; throws
// std::invalid_argument for an id >= num_actions.
[[nodiscard]] std::string_view action_name(ActionId a);
// The inverse of action_name; nullopt for any other spelling.
[[nodiscard]] std::optional<ActionId> parse_action(std::string_view name);

[[nodiscard]] std::string_view direction_name(Direction d);
[[nodiscard]] std::optional<Direction> parse_direction(std::string_view name);

struct WorldOptions {
    bool pull_enabled = true; // the 2015 study had pull
    bool noop_enabled = true; // added by the training interface, not the planner
};

class CleanupWorld {
public:
    // Validates the layout (grid size, rectangles inside the grid, unique
    // names, agent and blocks on distinct non-wall cells inside some room);
    // throws std::invalid_argument with the reason.
    explicit CleanupWorld(Layout layout, WorldOptions options = {});

    [[nodiscard]] const Layout& layout() const noexcept { return layout_; }
    [[nodiscard]] const WorldOptions& options() const noexcept { return options_; }
    [[nodiscard]] std::size_t num_blocks() const noexcept { return layout_.blocks.size(); }
    [[nodiscard]] std::size_t num_rooms() const noexcept { return layout_.rooms.size(); }
    [[nodiscard]] std::size_t num_doors() const noexcept { return layout_.doors.size(); }

    // The layout's start configuration as Positions.
    [[nodiscard]] Positions start() const;

    // --- Geometry -----------------------------------------------------------
    [[nodiscard]] bool in_grid(int x, int y) const noexcept;
    // First room (object order) whose strict interior holds (x, y).
    [[nodiscard]] std::optional<std::size_t> room_containing(int x, int y) const;
    // First room whose closed rectangle holds (x, y): the room whose walls apply.
    [[nodiscard]] std::optional<std::size_t> room_containing_closed(int x, int y) const;
    [[nodiscard]] std::optional<std::size_t> door_containing(int x, int y) const;
    // BURLAP's wallAt: (x, y) is on room's border and no door holds it.
    [[nodiscard]] bool wall_at(std::size_t room, int x, int y) const;
    [[nodiscard]] std::optional<std::size_t> block_at(const Positions& p, int x, int y) const;

    // --- Predicates (rooms strict interior, doors border inclusive) ---------
    [[nodiscard]] bool agent_in_room(const Positions& p, std::size_t room) const;
    [[nodiscard]] bool block_in_room(const Positions& p, std::size_t block, std::size_t room) const;
    [[nodiscard]] bool agent_in_door(const Positions& p, std::size_t door) const;
    [[nodiscard]] bool block_in_door(const Positions& p, std::size_t block, std::size_t door) const;

    // Index lookups by name; throw std::invalid_argument for unknown names.
    [[nodiscard]] std::size_t room_index(std::string_view name) const;
    [[nodiscard]] std::size_t door_index(std::string_view name) const;
    [[nodiscard]] std::size_t block_index(std::string_view name) const;

    // --- Dynamics -----------------------------------------------------------
    // The block pull would swap with, if pull's precondition holds.
    [[nodiscard]] std::optional<std::size_t> block_to_pull(const Positions& p) const;
    [[nodiscard]] bool applicable(const Positions& p, ActionId a) const;
    // In id order: N, S, E, W always; pull when enabled and its precondition
    // holds; noop when enabled.
    [[nodiscard]] std::vector<ActionId> applicable_actions(const Positions& p) const;
    // The successor of p under a. Throws std::invalid_argument if a is not
    // applicable in p or p does not match the layout's number of blocks.
    [[nodiscard]] Positions apply(const Positions& p, ActionId a) const;

    // The same rules on raw coordinates, in place, for callers that store
    // states compactly (StateSpace). Returns false (and changes nothing) if
    // a is not applicable; on success sets `facing` as the agent faces after.
    bool step(int& agent_x, int& agent_y, std::span<int> block_x, std::span<int> block_y, ActionId a,
              Direction& facing) const;

private:
    [[nodiscard]] std::size_t cell(int x, int y) const noexcept;
    // Blocked for an object moving into (x, y) while the agent's room is `room`.
    [[nodiscard]] bool blocked(int room, int x, int y) const noexcept;
    [[nodiscard]] static int block_at_xy(std::span<const int> bx, std::span<const int> by, int x, int y) noexcept;
    [[nodiscard]] int pull_candidate(int ax, int ay, std::span<const int> bx, std::span<const int> by) const noexcept;
    void check_positions(const Positions& p) const;

    Layout layout_;
    WorldOptions options_;
    std::vector<int> closed_room_of_cell_; // -1 where no room's closed rectangle holds the cell
    std::vector<std::uint8_t> wall_;       // rooms x cells: wall_at precomputed
};

} // namespace clicker::learner::cleanup
