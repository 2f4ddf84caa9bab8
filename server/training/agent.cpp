#include "server/training/agent.hpp"

#include <stdexcept>

namespace clicker::training {

int Agent::suggest(std::optional<learner::ActionId>)
{
    throw std::logic_error("this learner takes reward and punishment, not action suggestions");
}

std::optional<learner::ActionId> Agent::suggestible_action(std::string_view) const { return std::nullopt; }

} // namespace clicker::training
