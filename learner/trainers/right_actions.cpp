#include "learner/trainers/right_actions.hpp"

#include <algorithm>
#include <memory>
#include <stdexcept>
#include <utility>

namespace clicker::learner::trainers {

RightActionTest right_action_sets(std::vector<std::vector<ActionId>> right_actions)
{
    auto table = std::make_shared<const std::vector<std::vector<ActionId>>>(std::move(right_actions));
    return [table](StateId s, ActionId a) {
        const auto& right = table->at(s);
        return std::find(right.begin(), right.end(), a) != right.end();
    };
}

RightActionTest right_action_policy(std::vector<ActionId> policy)
{
    auto table = std::make_shared<const std::vector<ActionId>>(std::move(policy));
    return [table](StateId s, ActionId a) { return table->at(s) == a; };
}

std::vector<ActionId> right_actions_in(const RightActionTest& is_right, StateId s, std::size_t num_actions)
{
    if (!is_right) {
        throw std::invalid_argument("right-action test is empty");
    }
    std::vector<ActionId> right;
    for (ActionId a = 0; a < num_actions; ++a) {
        if (is_right(s, a)) {
            right.push_back(a);
        }
    }
    return right;
}

} // namespace clicker::learner::trainers
