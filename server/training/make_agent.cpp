#include "server/training/make_agent.hpp"

#include "server/training/chase_agent.hpp"
#include "server/training/cleanup_agent.hpp"
#include "server/training/sokoban_agent.hpp"

#include <stdexcept>

namespace clicker::training {

std::unique_ptr<Agent> make_agent(const BlockSpec& spec, const learner::cleanup::Environment* environment,
                                  std::shared_ptr<const learner::planning::EnvironmentPlans> plans, std::uint64_t seed,
                                  std::shared_ptr<learner::burlap2015::PlanMemo> memo)
{
    switch (spec.domain) {
    case Domain::cleanup:
        if (!environment) {
            throw std::invalid_argument("a Cleanup block needs its environment");
        }
        return std::make_unique<CleanupAgent>(spec, *environment, std::move(plans), seed, std::move(memo));
    case Domain::chase: return std::make_unique<ChaseAgent>(spec, seed);
    case Domain::sokoban: return std::make_unique<SokobanAgent>(spec, seed);
    }
    throw std::invalid_argument("unknown domain");
}

} // namespace clicker::training
