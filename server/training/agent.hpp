#pragma once
// What a live training session drives, whatever the domain: the learner the
// block names together with the environment it acts in. The session asks it
// for an action (with the uncertainty LAMBDAS turns into speed), applies the
// action, and credits the participant's input by the block's input mode.
//
// Every implementation is deterministic: the same block, seed and sequence
// of calls give the same actions and the same learner state, which is what
// lets a session be rebuilt by replaying its stored steps.

#include "learner/core/types.hpp"

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <string_view>

namespace clicker::training {

struct Choice {
    learner::ActionId action = 0;
    double entropy = 0.0;           // normalised, in the state where the action is chosen
    std::size_t num_applicable = 0; // |A(s)|, the entropy's log base
    Eigen::VectorXd distribution;   // P(a | s, F) over all of the domain's actions
};

class Agent {
public:
    virtual ~Agent() = default;
    Agent(const Agent&) = delete;
    Agent& operator=(const Agent&) = delete;

    // The learner's action in the current state, with its uncertainty.
    [[nodiscard]] virtual Choice choose() = 0;
    // Takes the action: the environment moves on.
    virtual void apply(learner::ActionId action) = 0;
    // Feedback input: the window's credited value for the last applied action.
    virtual void credit(learner::Feedback feedback) = 0;
    // Action input: the participant's suggestion for the last applied action
    // (none: no input). Returns the shaping value it was credited as (Raza's
    // Omega: +1 matched, -1 not, 0 none). Throws std::logic_error for an
    // agent without action input.
    virtual int suggest(std::optional<learner::ActionId> suggested);

    // The fixed part of the page's drawing (welcome.environment).
    [[nodiscard]] virtual nlohmann::json environment_json() const = 0;
    // The current state as the page draws it (welcome.state).
    [[nodiscard]] virtual nlohmann::json state_json() const = 0;
    // After apply(): the step message's fields besides index and action.
    [[nodiscard]] virtual nlohmann::json step_fields() const = 0;
    // A compact encoding of the current state (training_steps.state_before).
    [[nodiscard]] virtual std::string state_key() const = 0;
    [[nodiscard]] virtual std::string action_name(learner::ActionId a) const = 0;
    // An action the participant may suggest, by its wire name.
    [[nodiscard]] virtual std::optional<learner::ActionId> suggestible_action(std::string_view name) const;

    // The learner's greedy policy is the target policy (the "learned" stop rule).
    [[nodiscard]] virtual bool learned() const = 0;
    // A compact summary of what the learner believes, stored with every step (or null).
    [[nodiscard]] virtual nlohmann::json beliefs() const = 0;
    // Everything that determines the learner's future choices, for tests
    // and rebuild checks (may be large).
    [[nodiscard]] virtual nlohmann::json learner_state() const { return beliefs(); }
    // Whether `a` is optimal for the block's target task in the current
    // state; nullopt where that is not known (or not scored).
    [[nodiscard]] virtual std::optional<bool> optimal(learner::ActionId a) const = 0;
    // The target task's goal holds now (Cleanup's verification rule).
    [[nodiscard]] virtual bool at_target_goal() const { return false; }
    // Facts for the block's summary (episodes, wins, ...): a JSON object.
    [[nodiscard]] virtual nlohmann::json facts() const { return nlohmann::json::object(); }

protected:
    Agent() = default;
};

} // namespace clicker::training
