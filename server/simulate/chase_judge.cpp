#include "server/simulate/chase_judge.hpp"

#include "learner/chase/chase_task.hpp"

#include <array>
#include <string_view>

namespace clicker::simulate {

namespace lch = learner::chase;
using nlohmann::json;

namespace {

// In the order of lch::Edge (docs/PROTOCOL.md, "chase").
constexpr std::array<std::string_view, lch::num_edges> edge_names{"north", "south", "east", "west"};

std::optional<lch::Edge> parse_edge(const json& name)
{
    if (!name.is_string()) {
        return std::nullopt;
    }
    for (std::size_t e = 0; e < edge_names.size(); ++e) {
        if (name.get_ref<const std::string&>() == edge_names[e]) {
            return static_cast<lch::Edge>(e);
        }
    }
    return std::nullopt;
}

} // namespace

std::optional<learner::StateId> parse_arrival(const json& arrival)
{
    if (!arrival.is_object()) {
        return std::nullopt;
    }
    const auto edge = parse_edge(arrival.value("edge", json()));
    const json point = arrival.value("point", json());
    if (!edge || !point.is_number_unsigned() || point.get<std::size_t>() >= lch::points_per_edge) {
        return std::nullopt;
    }
    return lch::observation(*edge, point.get<std::size_t>());
}

std::optional<learner::StateId> ChaseJudge::shown_state(const json& state) const
{
    return state.is_object() ? parse_arrival(state.value("arrival", json())) : std::nullopt;
}

std::optional<learner::StateId> ChaseJudge::acted_in(const json& step, std::optional<learner::StateId>) const
{
    // The next arrival is drawn whatever the agent did, so the step says
    // which object its action answered; that is the one the human judges.
    return step.is_object() ? parse_arrival(step.value("observed", json())) : std::nullopt;
}

std::optional<learner::ActionId> ChaseJudge::action_of(const std::string& name) const
{
    const auto edge = parse_edge(json(name));
    return edge ? std::optional(lch::action_toward(*edge)) : std::nullopt;
}

std::string ChaseJudge::action_name(learner::ActionId a) const
{
    return std::string(edge_names.at(static_cast<std::size_t>(lch::action_edge(a))));
}

std::optional<bool> ChaseJudge::judge(learner::StateId s, learner::ActionId a) const
{
    return lch::ChaseTask::is_right(s, a);
}

int ChaseJudge::progress(int so_far, const JudgedStep& step) const { return step.seen_right ? so_far + 1 : 0; }

} // namespace clicker::simulate
