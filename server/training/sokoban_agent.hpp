#pragma once
// The agent of a Sokoban block (Raza et al., learner/sokoban and
// learner/shaping): tabular Q-learning shaped by the participant, from
// reward assignment (q_sfra) or action assignment (q_sfaa), with the block's
// alpha, gamma and epsilon, in the paper's 23-cell maze. Episodes start from
// the paper's start distribution; the move that wins or deadlocks is an
// ordinary step, and the terminal state's one action, `exit`, is a step of
// its own after which the next episode starts (docs/PROTOCOL.md). Start
// states come from their own generator, seeded from the session seed.

#include "learner/shaping/q_shaping.hpp"
#include "learner/sokoban/world.hpp"
#include "learner/speed/entropy.hpp"
#include "server/training/agent.hpp"
#include "server/training/block_spec.hpp"

#include <cstdint>
#include <optional>

namespace clicker::training {

class SokobanAgent final : public Agent {
public:
    // Throws std::invalid_argument for a learner other than q_sfra / q_sfaa.
    SokobanAgent(const BlockSpec& spec, std::uint64_t seed);

    [[nodiscard]] Choice choose() override;
    void apply(learner::ActionId action) override;
    void credit(learner::Feedback feedback) override;
    // Omega for the last step; a suggestion for an exit step (made while a
    // terminal state was on screen) counts as none.
    int suggest(std::optional<learner::ActionId> suggested) override;

    // {"domain","width","height","walls":[{x,y}],"goal":{x,y}}
    [[nodiscard]] nlohmann::json environment_json() const override;
    // {"agent":{x,y},"box":{x,y}}
    [[nodiscard]] nlohmann::json state_json() const override;
    // {"state","episode_end": null | {"outcome","final"}}
    [[nodiscard]] nlohmann::json step_fields() const override;
    // The world's state id (agent cell, box cell).
    [[nodiscard]] std::string state_key() const override;
    [[nodiscard]] std::string action_name(learner::ActionId a) const override;
    // The four moves.
    [[nodiscard]] std::optional<learner::ActionId> suggestible_action(std::string_view name) const override;
    // Sokoban has no "learned" rule (the block format allows it for SABL learners only).
    [[nodiscard]] bool learned() const override { return false; }
    // Null: the Q table is too large to store with every step.
    [[nodiscard]] nlohmann::json beliefs() const override { return nullptr; }
    // The Q table, row by state, and the visited states.
    [[nodiscard]] nlohmann::json learner_state() const override;
    // Starts a shortest box path to the goal; unknown (not scored, as in
    // the paper) in a terminal state, whose only action is exit.
    [[nodiscard]] std::optional<bool> optimal(learner::ActionId a) const override;
    // {"episodes","wins","losses"}: finished episodes.
    [[nodiscard]] nlohmann::json facts() const override;

    [[nodiscard]] const learner::sokoban::World& world() const { return world_; }
    [[nodiscard]] learner::StateId state() const { return state_; }

private:
    [[nodiscard]] nlohmann::json positions_json(learner::StateId s) const;

    learner::speed::EntropyBase entropy_;
    learner::sokoban::World world_;
    learner::shaping::QShaping learner_;
    learner::Rng starts_;
    learner::StateId state_ = 0;
    learner::Transition last_;
    std::optional<learner::StateId> episode_end_; // the terminal state the last exit left
    std::int64_t wins_ = 0;
    std::int64_t losses_ = 0;
};

} // namespace clicker::training
