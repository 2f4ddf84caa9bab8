#pragma once
// The vocabulary every learner, domain and trainer shares. Domains enumerate
// their states and actions, so a state or an action is an index.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <random>

namespace clicker::learner {

using StateId = std::size_t;
using ActionId = std::size_t;

// The deterministic engine used everywhere in the library; seeding it is the
// only source of randomness, so a run is a pure function of its seed.
using Rng = std::mt19937_64;

// One press of the participant, as the learner sees it after attribution.
enum class Feedback : std::int8_t { punish = -1, none = 0, reward = 1 };

// What the participant gave for one step: a reward/punish signal, or (action
// assignment) the action they suggested before the agent acted.
struct HumanInput {
    Feedback feedback = Feedback::none;
    std::optional<ActionId> suggested_action;
};

// One environment transition, with the domain's own reward (0 for the goal
// tasks that SABL learns, the terminal payoff for Q-learning in Sokoban).
struct Transition {
    StateId state = 0;
    ActionId action = 0;
    StateId next_state = 0;
    double reward = 0.0;
    bool terminal = false;
};

} // namespace clicker::learner
