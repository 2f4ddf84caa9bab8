#pragma once
// The generative task model of LAMBDAS / RSS 2015 (MacGlashan et al.) over
// the Cleanup world, as the 2015 study code (generalResearch
// commands.model3.TaskModule) enumerated it:
//  * lifted tasks l: agentInRoom(?agent, ?room) and blockInRoom(?block, ?room),
//    P(l | s) uniform over them;
//  * groundings t of l: every binding not already satisfied in s,
//    P(t | s, l) uniform;
//  * binding constraints c: conjunctions of propositions true in s that
//    describe the bound objects, P(c | s, l, t) uniform over them (the empty
//    constraint included, at most `max_components` components where a
//    proposition of arity k counts 1 + k);
//  * the machine sentence m(l, c): each proposition's name followed by its
//    parameter classes, the lifted task first, then the constraint.
//
// Propositions of the domain, in the domain's order (the order fixes the
// order of propositions inside a constraint, hence the machine sentence):
// agentInRoom, blockInRoom, agentInDoor, blockInDoor, then roomIs<C> and
// blockIs<C> for C in blue, green, magenta, red, yellow, then shape<S> for S
// in chair, bag, backpack, basket. Groundings of one proposition run over the
// objects in layout order, first parameter outermost. "In a room" is
// strictly inside its rectangle, "in a door" includes the border.

#include "learner/cleanup/layout.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace clicker::learner::language {

// A grounded proposition: a name, its parameter classes and the bound objects.
struct Proposition {
    std::string name;                 // e.g. "roomIsBlue"
    std::vector<std::string> classes; // e.g. {"room"}
    std::vector<std::string> objects; // e.g. {"room2"}

    friend bool operator==(const Proposition&, const Proposition&) = default;
};

// A conjunction of propositions, in the order the enumeration produced them.
using Constraint = std::vector<Proposition>;

// Every proposition true in `state`, in the domain order above.
[[nodiscard]] std::vector<Proposition> true_propositions(const cleanup::Layout& state);

enum class LiftedTask { agent_in_room, block_in_room };

// The lifted tasks, in the order the study code listed them.
[[nodiscard]] const std::vector<LiftedTask>& lifted_tasks();

// "agentInRoom" / "blockInRoom" and their parameter classes.
[[nodiscard]] Proposition lifted_proposition(LiftedTask l);

// One grounding of a lifted task with the binding constraints of its objects.
struct TaskGrounding {
    LiftedTask lifted = LiftedTask::agent_in_room;
    Proposition goal;                 // e.g. agentInRoom(agent0, room1)
    std::string name;                 // the log's spelling, "agentInRoom(agent0, room1)"
    double lifted_probability = 0.0;  // P(l | s)
    double grounding_probability = 0.0; // P(t | s, l)
    std::vector<Constraint> constraints; // P(c | s, l, t) = 1 / constraints.size()
};

// Number of components of a constraint: sum over its propositions of 1 + arity.
[[nodiscard]] std::size_t component_count(const Constraint& c);

// The binding constraints of `goal` in `state` (TaskModule's enumeration:
// the empty constraint; every non-empty subset of the "pure" propositions,
// whose objects are all bound; and, for every non-empty set of "connective"
// propositions, which mention a bound and an unbound object, every
// non-empty set of propositions about the newly mentioned objects that
// mentions all of them, alone and after each pure subset). Constraints with
// more than `max_components` components are left out.
[[nodiscard]] std::vector<Constraint> binding_constraints(const cleanup::Layout& state, const Proposition& goal,
                                                          std::size_t max_components = 12);

// Every grounding of every lifted task not satisfied in `state`, agentInRoom
// groundings first, then blockInRoom, in object order.
[[nodiscard]] std::vector<TaskGrounding> task_groundings(const cleanup::Layout& state,
                                                         std::size_t max_components = 12);

// The machine sentence m(l, c) as tokens, e.g. {"blockInRoom", "block",
// "room", "roomIsBlue", "room"}.
[[nodiscard]] std::vector<std::string> machine_sentence(LiftedTask l, const Constraint& c);

} // namespace clicker::learner::language
