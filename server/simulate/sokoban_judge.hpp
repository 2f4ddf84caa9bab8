#pragma once
// What a simulated human sees in a Sokoban block (Raza et al.): the agent
// and the box, and the move the agent made from the state shown before it.
// Right is the server's own scoring, learner::sokoban::World::is_optimal
// (the move starts a shortest box path to the goal), on the maze every
// Sokoban session plays (learner::sokoban::raza_layout). The exit from a
// terminal state is not judged, as the server does not score it.

#include "learner/sokoban/world.hpp"
#include "server/simulate/block_judge.hpp"

#include <memory>

namespace clicker::simulate {

// The maze of the wire format's `environment` ({"width", "height", "walls",
// "goal"}, docs/PROTOCOL.md), as the page draws it; nullopt if it is not one.
[[nodiscard]] std::optional<learner::sokoban::Layout> parse_sokoban_environment(const nlohmann::json& environment);

class SokobanJudge final : public BlockJudge {
public:
    explicit SokobanJudge(std::shared_ptr<const learner::sokoban::World> world);

    // {"agent": {"x", "y"}, "box": {"x", "y"}} in the world's cells.
    [[nodiscard]] std::optional<learner::StateId> shown_state(const nlohmann::json& state) const override;
    [[nodiscard]] std::optional<learner::ActionId> action_of(const std::string& name) const override;
    [[nodiscard]] std::string action_name(learner::ActionId a) const override;
    [[nodiscard]] std::optional<bool> judge(learner::StateId s, learner::ActionId a) const override;
    // The four moves (ids 0-3), in a live state only.
    [[nodiscard]] std::size_t suggestible_actions() const override { return 4; }
    [[nodiscard]] bool can_suggest_in(learner::StateId s) const override { return !world_->is_terminal(s); }
    // Sokoban blocks run a fixed number of steps: nothing to watch for.
    [[nodiscard]] int progress(int so_far, const JudgedStep& step) const override;

    [[nodiscard]] const learner::sokoban::World& world() const { return *world_; }

private:
    std::shared_ptr<const learner::sokoban::World> world_;
};

} // namespace clicker::simulate
