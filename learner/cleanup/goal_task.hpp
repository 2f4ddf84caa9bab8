#pragma once
// A goal task of the Cleanup world: a conjunction of agentInRoom /
// blockInRoom literals, named with BURLAP's spelling so that task names in
// the 2015 logs ("agentInRoom(agent0, room1)") parse and print unchanged.

#include "learner/cleanup/cleanup_world.hpp"
#include "learner/cleanup/layout.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace clicker::learner::cleanup {

enum class Predicate { agent_in_room, block_in_room };

struct Literal {
    Predicate predicate = Predicate::agent_in_room;
    std::size_t block = 0; // ignored for agent_in_room
    std::size_t room = 0;

    friend bool operator==(const Literal&, const Literal&) = default;
};

class GoalTask {
public:
    // Throws std::invalid_argument for no literals or indices outside layout.
    GoalTask(const Layout& layout, std::vector<Literal> literals);

    // Parses a name as printed by name(): literals joined by " & ", each
    // spelled "agentInRoom(<agent>, <room>)" or "blockInRoom(<block>, <room>)"
    // with the layout's object names. Throws std::invalid_argument.
    [[nodiscard]] static GoalTask parse(const Layout& layout, std::string_view name);

    [[nodiscard]] bool satisfied(const CleanupWorld& world, const Positions& p) const;
    [[nodiscard]] const std::string& name() const noexcept { return name_; }
    [[nodiscard]] const std::vector<Literal>& literals() const noexcept { return literals_; }

    friend bool operator==(const GoalTask& a, const GoalTask& b) { return a.literals_ == b.literals_; }

private:
    std::vector<Literal> literals_;
    std::string name_;
};

// Every single-literal task (agentInRoom for each room, then blockInRoom for
// each block and room, in object order) not already satisfied at `start`.
// This is the 2015 hypothesis set; the order in which the study logged it
// (environments.json task_hypotheses) came from Java hash iteration and is
// not reproduced here, so callers replaying the logs take the order from the
// study data and parse each name.
[[nodiscard]] std::vector<GoalTask> hypothesis_space(const CleanupWorld& world, const Positions& start);

} // namespace clicker::learner::cleanup
