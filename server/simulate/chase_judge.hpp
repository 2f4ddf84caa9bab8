#pragma once
// What a simulated human sees in a chase block (Loftin et al.): the object
// arriving at a point of an edge, and the edge the agent ran toward. Right
// is the learner's own target, learner::chase::ChaseTask::is_right (run
// toward the edge the object comes from), the definition the server scores
// each step's `optimal` with. Stateless, so one judge serves every block.

#include "server/simulate/block_judge.hpp"

namespace clicker::simulate {

// {"edge": "north|south|east|west", "point": 0..2} as an observation id, or nullopt.
[[nodiscard]] std::optional<learner::StateId> parse_arrival(const nlohmann::json& arrival);

class ChaseJudge final : public BlockJudge {
public:
    // {"arrival": {...}}: the object the agent is about to act on.
    [[nodiscard]] std::optional<learner::StateId> shown_state(const nlohmann::json& state) const override;
    // The step's `observed` arrival: the object its action answered.
    [[nodiscard]] std::optional<learner::StateId> acted_in(const nlohmann::json& step,
                                                           std::optional<learner::StateId> shown_before) const override;
    [[nodiscard]] std::optional<learner::ActionId> action_of(const std::string& name) const override;
    [[nodiscard]] std::string action_name(learner::ActionId a) const override;
    [[nodiscard]] std::optional<bool> judge(learner::StateId s, learner::ActionId a) const override;
    // A run of actions the participant saw as right; a wrong one starts it again.
    [[nodiscard]] int progress(int so_far, const JudgedStep& step) const override;
};

} // namespace clicker::simulate
