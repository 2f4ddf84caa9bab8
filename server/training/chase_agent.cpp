#include "server/training/chase_agent.hpp"

#include "learner/bandit/contextual_sabl.hpp"
#include "learner/bandit/isabl.hpp"
#include "learner/bandit/numeric_baseline.hpp"
#include "learner/baselines/coach.hpp"
#include "learner/baselines/tamer.hpp"
#include "learner/speed/entropy.hpp"

#include <stdexcept>

namespace clicker::training {

namespace lch = learner::chase;
namespace lb = learner::bandit;

namespace {

// A fixed odd constant (the golden ratio's), so the arrivals' generator is
// seeded differently from the learner's but still only by the session seed.
constexpr std::uint64_t arrivals_stream = 0x9E3779B97F4A7C15ULL;

const char* edge_name(lch::Edge e)
{
    switch (e) {
    case lch::Edge::north: return "north";
    case lch::Edge::south: return "south";
    case lch::Edge::east: return "east";
    case lch::Edge::west: return "west";
    }
    return "?";
}

nlohmann::json arrival_json(learner::StateId o)
{
    return {{"edge", edge_name(lch::arrival_edge(o))}, {"point", lch::arrival_point(o)}};
}

std::unique_ptr<learner::Learner> make_learner(const BlockSpec& spec, learner::Rng rng)
{
    const auto& l = spec.learner;
    switch (l.kind) {
    case LearnerKind::contextual_sabl: {
        if (l.strategies.size() != 1) {
            throw std::invalid_argument("contextual_sabl needs exactly one strategy (the trainer's mu+, mu-, epsilon)");
        }
        const auto& s = l.strategies[0];
        return std::make_unique<lb::ContextualSabl>(lch::num_observations, lch::num_actions,
                                                    learner::FeedbackStrategy{s.name, s.mu_plus, s.mu_minus, s.epsilon},
                                                    l.epsilon, std::move(rng));
    }
    case LearnerKind::isabl: {
        lb::IsablOptions o;
        if (!l.strategies.empty()) {
            o.trainer_epsilon = l.strategies[0].epsilon;
        }
        o.explore_epsilon = l.epsilon;
        return std::make_unique<lb::ISabl>(lch::num_observations, lch::num_actions, o, std::move(rng));
    }
    case LearnerKind::m0:
    case LearnerKind::m_plus0:
        return std::make_unique<lb::NumericBaseline>(
            lch::num_observations, lch::num_actions,
            l.kind == LearnerKind::m0 ? lb::NumericVariant::m_minus_0 : lb::NumericVariant::m_plus_0, std::move(rng),
            l.alpha, l.epsilon);
    case LearnerKind::tamer: {
        learner::baselines::TamerConfig c;
        c.alpha = l.alpha;
        return std::make_unique<learner::baselines::Tamer>(
            learner::shaping::ActionTable(lch::num_observations, lch::num_actions), c, std::move(rng));
    }
    case LearnerKind::coach: {
        learner::baselines::CoachConfig c;
        c.alpha = l.alpha;
        return std::make_unique<learner::baselines::Coach>(
            learner::shaping::ActionTable(lch::num_observations, lch::num_actions), c, std::move(rng));
    }
    default:
        throw std::invalid_argument(std::string("the chase task cannot run the ") + learner_kind_name(l.kind) +
                                    " learner");
    }
}

} // namespace

ChaseAgent::ChaseAgent(const BlockSpec& spec, std::uint64_t seed)
    : entropy_(spec.speed.entropy), learner_(make_learner(spec, learner::Rng(seed))), task_(learner::Rng(seed ^ arrivals_stream))
{
    if (spec.learner.kind == LearnerKind::isabl) {
        isabl_ = static_cast<lb::ISabl*>(learner_.get());
    }
}

ChaseAgent::~ChaseAgent() = default;

Choice ChaseAgent::choose()
{
    Choice c;
    const auto o = task_.current();
    c.distribution = learner_->action_distribution(o);
    c.num_applicable = lch::num_actions;
    c.entropy = learner::speed::action_entropy(c.distribution, c.num_applicable, entropy_);
    c.action = learner_->choose_action(o);
    return c;
}

void ChaseAgent::apply(learner::ActionId action)
{
    last_ = task_.step(action);
    ++(lch::chases_away(last_.state, action) ? chased_ : entered_);
}

void ChaseAgent::credit(learner::Feedback feedback) { learner_->observe(last_, learner::HumanInput{feedback, std::nullopt}); }

nlohmann::json ChaseAgent::environment_json() const
{
    return {{"domain", "chase"},
            {"edges", {"north", "south", "east", "west"}},
            {"points_per_edge", lch::points_per_edge}};
}

nlohmann::json ChaseAgent::state_json() const { return {{"arrival", arrival_json(task_.current())}}; }

nlohmann::json ChaseAgent::step_fields() const
{
    return {{"observed", arrival_json(last_.state)},
            {"outcome", lch::chases_away(last_.state, last_.action) ? "chased_away" : "entered"},
            {"state", state_json()}};
}

std::string ChaseAgent::state_key() const { return std::to_string(task_.current()); }

std::string ChaseAgent::action_name(learner::ActionId a) const { return edge_name(lch::action_edge(a)); }

std::optional<learner::ActionId> ChaseAgent::greedy(learner::StateId o) const
{
    if (isabl_) {
        return isabl_->policy()[o];
    }
    const Eigen::VectorXd p = learner_->action_distribution(o);
    const double best = p.maxCoeff();
    std::optional<learner::ActionId> out;
    for (Eigen::Index a = 0; a < p.size(); ++a) {
        if (p[a] == best) {
            if (out) {
                return std::nullopt;
            }
            out = static_cast<learner::ActionId>(a);
        }
    }
    return out;
}

std::size_t ChaseAgent::correct_observations() const
{
    const auto target = lch::target_policy();
    std::size_t correct = 0;
    for (learner::StateId o = 0; o < lch::num_observations; ++o) {
        correct += greedy(o) == target[o] ? 1 : 0; // a tie is not a decision, so not correct
    }
    return correct;
}

bool ChaseAgent::learned() const { return correct_observations() == lch::num_observations; }

nlohmann::json ChaseAgent::beliefs() const
{
    nlohmann::json policy = nlohmann::json::array();
    nlohmann::json distribution = nlohmann::json::array();
    for (learner::StateId o = 0; o < lch::num_observations; ++o) {
        const auto g = greedy(o);
        policy.push_back(g ? nlohmann::json(action_name(*g)) : nlohmann::json(nullptr));
        const Eigen::VectorXd p = learner_->action_distribution(o);
        distribution.push_back(std::vector<double>(p.data(), p.data() + p.size()));
    }
    return {{"policy", policy}, {"distribution", distribution}};
}

std::optional<bool> ChaseAgent::optimal(learner::ActionId a) const { return lch::chases_away(task_.current(), a); }

nlohmann::json ChaseAgent::facts() const
{
    // accuracy: the share of the 12 arrivals the learned (greedy) policy
    // chases away, Loftin et al.'s "acts correctly in N% of cases" (their bonus rule).
    return {{"chased_away", chased_},
            {"entered", entered_},
            {"accuracy", static_cast<double>(correct_observations()) / static_cast<double>(lch::num_observations)}};
}

} // namespace clicker::training
