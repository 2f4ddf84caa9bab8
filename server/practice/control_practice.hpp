#pragma once
// Direct-control practice (Raza et al., section 7.3: "win the game two times
// as well as lose the game two times"): the participant moves the agent; a
// move that puts the box on the goal wins the episode, a move into a deadlock
// loses it (the box cannot be pulled back, section 6), and either way the
// next episode starts at once from a fresh start of the paper's distribution
// (World::sample_start). Pure and deterministic for a seed: replaying the
// stored moves rebuilds the same state.

#include "learner/core/types.hpp"
#include "learner/sokoban/world.hpp"

#include <memory>
#include <string_view>

namespace clicker::practice {

enum class MoveResult { moved, blocked, win, loss };
[[nodiscard]] std::string_view result_name(MoveResult r);

struct MoveOutcome {
    learner::StateId before = 0;
    learner::ActionId action = 0;
    learner::StateId after = 0; // where the move led (a won or lost state included)
    MoveResult result = MoveResult::moved;
    int episode = 0;            // the episode the move belongs to, from 0
};

class ControlPractice {
public:
    ControlPractice(std::shared_ptr<const learner::sokoban::World> world, int wins_needed, int losses_needed,
                    std::uint64_t seed);

    // One of the four moves (0-3); throws std::invalid_argument otherwise.
    MoveOutcome move(learner::ActionId m);

    [[nodiscard]] learner::StateId state() const { return state_; }
    [[nodiscard]] int wins() const { return wins_; }
    [[nodiscard]] int losses() const { return losses_; }
    [[nodiscard]] int episode() const { return episode_; }
    [[nodiscard]] int moves() const { return moves_; }
    [[nodiscard]] int wins_needed() const { return wins_needed_; }
    [[nodiscard]] int losses_needed() const { return losses_needed_; }
    [[nodiscard]] bool passed() const { return wins_ >= wins_needed_ && losses_ >= losses_needed_; }
    [[nodiscard]] const learner::sokoban::World& world() const { return *world_; }

private:
    learner::StateId fresh_start();

    std::shared_ptr<const learner::sokoban::World> world_;
    int wins_needed_;
    int losses_needed_;
    learner::Rng rng_;
    learner::StateId state_ = 0;
    int wins_ = 0;
    int losses_ = 0;
    int episode_ = 0;
    int moves_ = 0;
};

} // namespace clicker::practice
