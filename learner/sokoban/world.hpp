#pragma once
// Single-box Sokoban as Raza et al. use it (shared/seeds/002, section 6 and
// 7.4): the agent moves north/south/east/west, pushes the box (never pulls
// it), and a move into a wall, or a push of the box into a wall, leaves
// everything in place. A state is (agent cell, box cell).
//
// Terminal states follow the Berkeley-gridworld convention the paper cites
// for its "extra step ... to take an exit action from the terminal state"
// (section 8): the move that puts the box on the goal, or into a deadlock,
// pays 0 and is not terminal; in the terminal state the only action is
// `exit`, which pays the terminal reward and ends the episode. The paper
// gives no reward values; we use win +1, loss -1, 0 for every move.
//
// A deadlock is any state from which no sequence of moves puts the box on
// the goal, computed exactly over the joint state space (this includes the
// box in a non-goal corner, and states where the agent is shut off from the
// side it would have to push from).

#include "learner/core/types.hpp"
#include "learner/sokoban/layout.hpp"
#include "learner/sokoban/solver.hpp"

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace clicker::learner::sokoban {

namespace action {
inline constexpr ActionId north = 0; // y - 1
inline constexpr ActionId south = 1; // y + 1
inline constexpr ActionId east = 2;  // x + 1
inline constexpr ActionId west = 3;  // x - 1
inline constexpr ActionId exit = 4;  // the only action of a terminal state
inline constexpr std::size_t count = 5;
} // namespace action

[[nodiscard]] std::string_view action_name(ActionId a);

enum class Status { live, win, loss };

struct Rewards {
    double win = 1.0;  // paid by exit when the box is on the goal
    double loss = -1.0; // paid by exit in a deadlock
    double move = 0.0;  // paid by every move
};

class World {
public:
    // Throws std::invalid_argument if the goal is a wall, the map has fewer
    // than two free cells, or a ':' cell is the goal.
    explicit World(Layout layout, Rewards rewards = {});

    [[nodiscard]] const Layout& layout() const { return layout_; }
    [[nodiscard]] const Rewards& rewards() const { return rewards_; }

    // Free cells, numbered row-major (the goal is a free cell).
    [[nodiscard]] std::size_t num_cells() const { return cells_.size(); }
    [[nodiscard]] Cell cell(std::size_t index) const { return cells_.at(index); }

    // Every (agent, box) pair of distinct free cells: n (n - 1) states.
    [[nodiscard]] std::size_t num_states() const { return num_cells() * (num_cells() - 1); }
    [[nodiscard]] static constexpr std::size_t num_actions() { return action::count; }

    // Throws std::invalid_argument for a wall, an off-map cell or agent == box.
    [[nodiscard]] StateId state(Cell agent, Cell box) const;
    [[nodiscard]] Cell agent(StateId s) const;
    [[nodiscard]] Cell box(StateId s) const;

    [[nodiscard]] Status status(StateId s) const;
    [[nodiscard]] bool is_terminal(StateId s) const { return status(s) != Status::live; }

    // The four moves in a live state, {exit} in a terminal one.
    [[nodiscard]] std::vector<ActionId> applicable_actions(StateId s) const;

    // One step of the game. Throws std::invalid_argument for an action not
    // applicable in s.
    [[nodiscard]] Transition step(StateId s, ActionId a) const;

    // The raw push dynamics of move m (0-3), whatever the state's status.
    [[nodiscard]] StateId move(StateId s, ActionId m) const;

    // Fewest moves until the box is on the goal (0 when it is), or
    // `unreachable` (-1) in a deadlock.
    [[nodiscard]] int distance(StateId s) const;

    // The actions that start some shortest solution: the moves m with
    // distance(move(s, m)) == distance(s) - 1 in a live state (several when
    // there are ties), {exit} in a terminal state. Every feedback is scored
    // against this set.
    [[nodiscard]] std::vector<ActionId> optimal_actions(StateId s) const;
    [[nodiscard]] bool is_optimal(StateId s, ActionId a) const;

    // The paper's start distribution (section 7.4): the box uniformly on one
    // of the map's ':' cells, then the agent uniformly on one of the other
    // free cells. Throws std::logic_error if the map draws no ':' cell.
    [[nodiscard]] StateId sample_start(Rng& rng) const;

    // The start drawn with 'A' and 'B', if the map draws both.
    [[nodiscard]] std::optional<StateId> fixed_start() const;

    // The map with the state drawn in: 'A' agent, 'B' box, '*' box on goal,
    // '+' agent on goal; lines end with '\n'.
    [[nodiscard]] std::string render(StateId s) const;

private:
    [[nodiscard]] std::size_t cell_index(Cell c) const; // throws for walls
    [[nodiscard]] StateId encode(std::size_t agent, std::size_t box) const;

    Layout layout_;
    Rewards rewards_;
    std::vector<Cell> cells_;
    std::vector<int> index_of_; // per map cell: free-cell index, or -1
    std::vector<std::array<StateId, 4>> next_;
    std::vector<int> distance_;
    std::vector<std::size_t> box_starts_; // free-cell indices
};

// applicable_actions(s) for every state, as the tabular learners take it.
[[nodiscard]] std::vector<std::vector<ActionId>> applicable_table(const World& world);

} // namespace clicker::learner::sokoban
