#include "server/simulate/cleanup_judge.hpp"

#include "learner/cleanup/cleanup_world.hpp"

namespace clicker::simulate {

using nlohmann::json;

std::optional<learner::cleanup::Positions> parse_positions(const json& state)
{
    if (!state.is_object() || !state.contains("agent") || !state["agent"].is_object() || !state.contains("blocks") ||
        !state["blocks"].is_array()) {
        return std::nullopt;
    }
    const json& a = state["agent"];
    if (!a.value("x", json()).is_number_integer() || !a.value("y", json()).is_number_integer()) {
        return std::nullopt;
    }
    learner::cleanup::Positions p;
    p.agent_x = a["x"].get<int>();
    p.agent_y = a["y"].get<int>();
    if (const auto d = learner::cleanup::parse_direction(a.value("direction", std::string("south")))) {
        p.direction = *d;
    }
    for (const auto& b : state["blocks"]) {
        if (!b.is_object() || !b.value("x", json()).is_number_integer() || !b.value("y", json()).is_number_integer()) {
            return std::nullopt;
        }
        p.block_x.push_back(b["x"].get<int>());
        p.block_y.push_back(b["y"].get<int>());
    }
    return p;
}

CleanupJudge::CleanupJudge(std::shared_ptr<const learner::planning::EnvironmentPlans> plans, const std::string& target_task)
    : plans_(std::move(plans)), task_(plans_->task_index(target_task))
{
}

std::optional<learner::StateId> CleanupJudge::state_of(const learner::cleanup::Positions& p) const
{
    return plans_->space()->find(p);
}

bool CleanupJudge::is_right(learner::StateId s, learner::ActionId a) const
{
    return (plans_->planner(task_)->optimal_mask(s) >> a) & 1U;
}

bool CleanupJudge::at_goal(learner::StateId s) const { return plans_->planner(task_)->is_goal(s); }

std::optional<learner::StateId> CleanupJudge::shown_state(const json& state) const
{
    const auto p = parse_positions(state);
    return p ? state_of(*p) : std::nullopt;
}

std::optional<learner::ActionId> CleanupJudge::action_of(const std::string& name) const
{
    return learner::cleanup::parse_action(name);
}

std::string CleanupJudge::action_name(learner::ActionId a) const
{
    return std::string(learner::cleanup::action_name(a));
}

int CleanupJudge::progress(int so_far, const JudgedStep& step) const
{
    // Counted, not reset: the dog may step out of the goal and back while the participant watches.
    return so_far + (step.after && at_goal(*step.after) ? 1 : 0);
}

} // namespace clicker::simulate
