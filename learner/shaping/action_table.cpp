#include "learner/shaping/action_table.hpp"

#include <algorithm>
#include <random>
#include <stdexcept>
#include <string>

namespace clicker::learner::shaping {

namespace {

std::vector<std::vector<ActionId>> every_action(std::size_t num_states, std::size_t num_actions)
{
    std::vector<ActionId> all(num_actions);
    for (ActionId a = 0; a < num_actions; ++a)
        all[a] = a;
    return std::vector<std::vector<ActionId>>(num_states, all);
}

} // namespace

ActionTable::ActionTable(std::size_t num_states, std::size_t num_actions)
    : ActionTable(every_action(num_states, num_actions), num_actions)
{
}

ActionTable::ActionTable(std::vector<std::vector<ActionId>> applicable, std::size_t num_actions)
    : applicable_(std::move(applicable)), num_actions_(num_actions)
{
    if (applicable_.empty())
        throw std::invalid_argument("action table: no states");
    if (num_actions_ == 0)
        throw std::invalid_argument("action table: no actions");
    for (std::size_t s = 0; s < applicable_.size(); ++s) {
        std::vector<ActionId> sorted = applicable_[s];
        if (sorted.empty())
            throw std::invalid_argument("action table: state " + std::to_string(s) + " has no action");
        std::sort(sorted.begin(), sorted.end());
        if (sorted.back() >= num_actions_)
            throw std::invalid_argument("action table: state " + std::to_string(s) + " lists action "
                                        + std::to_string(sorted.back()));
        if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
            throw std::invalid_argument("action table: state " + std::to_string(s) + " repeats an action");
    }
}

const std::vector<ActionId>& ActionTable::actions(StateId s) const
{
    if (s >= applicable_.size())
        throw std::invalid_argument("action table: no state " + std::to_string(s));
    return applicable_[s];
}

bool ActionTable::applicable(StateId s, ActionId a) const
{
    const std::vector<ActionId>& set = actions(s);
    return std::find(set.begin(), set.end(), a) != set.end();
}

double ActionTable::max(StateId s, const Eigen::Ref<const Eigen::VectorXd>& row) const
{
    const std::vector<ActionId>& set = actions(s);
    double best = row(static_cast<Eigen::Index>(set.front()));
    for (const ActionId a : set)
        best = std::max(best, row(static_cast<Eigen::Index>(a)));
    return best;
}

std::vector<ActionId> ActionTable::argmax(StateId s, const Eigen::Ref<const Eigen::VectorXd>& row) const
{
    const double best = max(s, row);
    std::vector<ActionId> out;
    for (const ActionId a : actions(s)) {
        if (row(static_cast<Eigen::Index>(a)) == best)
            out.push_back(a);
    }
    return out;
}

ActionId uniform_pick(const std::vector<ActionId>& set, Rng& rng)
{
    if (set.empty())
        throw std::invalid_argument("uniform_pick: empty set");
    if (set.size() == 1)
        return set.front();
    std::uniform_int_distribution<std::size_t> pick(0, set.size() - 1);
    return set[pick(rng)];
}

} // namespace clicker::learner::shaping
