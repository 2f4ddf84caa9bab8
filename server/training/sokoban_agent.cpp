#include "server/training/sokoban_agent.hpp"

#include "learner/sokoban/raza_layout.hpp"
#include "learner/speed/entropy.hpp"

#include <stdexcept>

namespace clicker::training {

namespace ls = learner::sokoban;

namespace {

// See chase_agent.cpp: a second stream from the same seed, for start states.
constexpr std::uint64_t starts_stream = 0x9E3779B97F4A7C15ULL;

learner::shaping::QShapingConfig config_of(const BlockSpec& spec)
{
    if (spec.learner.kind != LearnerKind::q_sfra && spec.learner.kind != LearnerKind::q_sfaa) {
        throw std::invalid_argument(std::string("a Sokoban block cannot run the ") +
                                    learner_kind_name(spec.learner.kind) + " learner; use q_sfra or q_sfaa");
    }
    learner::shaping::QShapingConfig c;
    c.mode = spec.learner.kind == LearnerKind::q_sfaa ? learner::shaping::Mode::sfaa : learner::shaping::Mode::sfra;
    c.alpha = spec.learner.alpha;
    c.gamma = spec.learner.gamma;
    c.epsilon = spec.learner.epsilon;
    return c;
}

nlohmann::json cell_json(ls::Cell c) { return {{"x", c.x}, {"y", c.y}}; }

} // namespace

SokobanAgent::SokobanAgent(const BlockSpec& spec, std::uint64_t seed)
    : entropy_(spec.speed.entropy), world_(ls::raza_layout()),
      learner_(learner::shaping::ActionTable(ls::applicable_table(world_), ls::World::num_actions()), config_of(spec),
               learner::Rng(seed)),
      starts_(seed ^ starts_stream)
{
    state_ = world_.sample_start(starts_);
}

Choice SokobanAgent::choose()
{
    Choice c;
    c.distribution = learner_.action_distribution(state_);
    c.num_applicable = world_.applicable_actions(state_).size();
    c.entropy = learner::speed::action_entropy(c.distribution, c.num_applicable, entropy_);
    c.action = learner_.choose_action(state_);
    return c;
}

void SokobanAgent::apply(learner::ActionId action)
{
    last_ = world_.step(state_, action);
    episode_end_.reset();
    if (last_.terminal) {
        episode_end_ = state_;
        ++(world_.status(state_) == ls::Status::win ? wins_ : losses_);
        state_ = world_.sample_start(starts_);
    } else {
        state_ = last_.next_state;
    }
}

void SokobanAgent::credit(learner::Feedback feedback)
{
    learner_.observe(last_, learner::HumanInput{feedback, std::nullopt});
}

int SokobanAgent::suggest(std::optional<learner::ActionId> suggested)
{
    if (learner_.config().mode != learner::shaping::Mode::sfaa) {
        return Agent::suggest(suggested);
    }
    if (last_.terminal) {
        // The state on screen was terminal: its only action is exit, which
        // nobody can suggest, so a suggestion there says nothing about it.
        suggested.reset();
    }
    const learner::HumanInput input{learner::Feedback::none, suggested};
    const double omega = learner_.shaping_reward(last_, input);
    learner_.observe(last_, input);
    return static_cast<int>(omega);
}

nlohmann::json SokobanAgent::environment_json() const
{
    const auto& l = world_.layout();
    nlohmann::json walls = nlohmann::json::array();
    for (int y = 0; y < l.height; ++y) {
        for (int x = 0; x < l.width; ++x) {
            if (l.is_wall({x, y})) {
                walls.push_back(cell_json({x, y}));
            }
        }
    }
    return {{"domain", "sokoban"}, {"width", l.width}, {"height", l.height}, {"walls", walls}, {"goal", cell_json(l.goal)}};
}

nlohmann::json SokobanAgent::positions_json(learner::StateId s) const
{
    return {{"agent", cell_json(world_.agent(s))}, {"box", cell_json(world_.box(s))}};
}

nlohmann::json SokobanAgent::state_json() const { return positions_json(state_); }

nlohmann::json SokobanAgent::step_fields() const
{
    nlohmann::json end = nullptr;
    if (episode_end_) {
        end = {{"outcome", world_.status(*episode_end_) == ls::Status::win ? "win" : "loss"},
               {"final", positions_json(*episode_end_)}};
    }
    return {{"state", state_json()}, {"episode_end", end}};
}

std::string SokobanAgent::state_key() const { return std::to_string(state_); }

std::string SokobanAgent::action_name(learner::ActionId a) const { return std::string(ls::action_name(a)); }

std::optional<learner::ActionId> SokobanAgent::suggestible_action(std::string_view name) const
{
    for (learner::ActionId a = 0; a < 4; ++a) {
        if (ls::action_name(a) == name) {
            return a;
        }
    }
    return std::nullopt;
}

nlohmann::json SokobanAgent::learner_state() const
{
    const auto& q = learner_.q_table();
    nlohmann::json rows = nlohmann::json::array();
    nlohmann::json visited = nlohmann::json::array();
    for (Eigen::Index s = 0; s < q.rows(); ++s) {
        nlohmann::json row = nlohmann::json::array();
        for (Eigen::Index a = 0; a < q.cols(); ++a) {
            row.push_back(q(s, a));
        }
        rows.push_back(std::move(row));
        visited.push_back(learner_.visited(static_cast<learner::StateId>(s)));
    }
    return {{"q", rows}, {"visited", visited}};
}

std::optional<bool> SokobanAgent::optimal(learner::ActionId a) const
{
    if (world_.is_terminal(state_)) {
        return std::nullopt;
    }
    return world_.is_optimal(state_, a);
}

nlohmann::json SokobanAgent::facts() const
{
    return {{"episodes", wins_ + losses_}, {"wins", wins_}, {"losses", losses_}};
}

} // namespace clicker::training
