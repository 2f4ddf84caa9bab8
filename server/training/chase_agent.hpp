#pragma once
// The agent of a chase block (Loftin et al.'s contextual bandit,
// learner/chase): one of the contextual learners (SABL with a known
// strategy, I-SABL, the numeric baselines M-0 and M+0, tabular TAMER or
// COACH) acting on the arrivals of a ChaseTask. The target policy is "chase
// the object away" (run toward the edge it arrives from); `learned` holds
// when the learner's greedy choice is exactly that in all 12 observations.
// The arrivals come from their own generator, seeded from the session seed,
// so the learner's random draws never shift the sequence of arrivals.

#include "learner/chase/chase_task.hpp"
#include "learner/core/learner.hpp"
#include "learner/speed/entropy.hpp"
#include "server/training/agent.hpp"
#include "server/training/block_spec.hpp"

#include <cstdint>
#include <memory>

namespace clicker::learner::bandit {
class ISabl;
}

namespace clicker::training {

class ChaseAgent final : public Agent {
public:
    // Throws std::invalid_argument for a learner the chase task cannot run
    // (check_block reports those first).
    ChaseAgent(const BlockSpec& spec, std::uint64_t seed);
    ~ChaseAgent() override;

    [[nodiscard]] Choice choose() override;
    void apply(learner::ActionId action) override;
    void credit(learner::Feedback feedback) override;

    [[nodiscard]] nlohmann::json environment_json() const override;
    // {"arrival":{"edge","point"}}: the object the agent is about to act on.
    [[nodiscard]] nlohmann::json state_json() const override;
    // {"observed","outcome","state"} of the last applied action.
    [[nodiscard]] nlohmann::json step_fields() const override;
    // The observation index 0..11 (3 * edge + point).
    [[nodiscard]] std::string state_key() const override;
    [[nodiscard]] std::string action_name(learner::ActionId a) const override;
    [[nodiscard]] bool learned() const override;
    // {"policy": the greedy action per observation (null where tied),
    //  "distribution": P(a | o, F) per observation}.
    [[nodiscard]] nlohmann::json beliefs() const override;
    [[nodiscard]] std::optional<bool> optimal(learner::ActionId a) const override;
    // {"chased_away": n, "entered": n, "accuracy": share of arrivals the greedy policy chases away}
    [[nodiscard]] nlohmann::json facts() const override;

    // The greedy action in observation o, or nullopt when several tie.
    [[nodiscard]] std::optional<learner::ActionId> greedy(learner::StateId o) const;
    // How many of the 12 arrivals the greedy policy chases away.
    [[nodiscard]] std::size_t correct_observations() const;

private:
    learner::speed::EntropyBase entropy_;
    std::unique_ptr<learner::Learner> learner_;
    learner::bandit::ISabl* isabl_ = nullptr; // learner_ when it is I-SABL (its policy is lambda)
    learner::chase::ChaseTask task_;
    learner::Transition last_;
    std::int64_t chased_ = 0;
    std::int64_t entered_ = 0;
};

} // namespace clicker::training
