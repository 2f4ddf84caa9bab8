#include "learner/trainers/trainer_population.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace clicker::learner::trainers {

namespace {

const std::vector<std::string>& class_names()
{
    static const std::vector<std::string> names{"R+/P+", "R+/P-", "R-/P+", "R-/P-"};
    return names;
}

bool wants_reward(const std::string& cls) { return cls.rfind("R+", 0) == 0; }
bool wants_punish(const std::string& cls) { return cls.size() >= 5 && cls.compare(3, 2, "P+") == 0; }

// Feedback chances (reward, punish) in the class: reward > 1/2 is R+, punish > 1/2 is P+
// (mu = 1 - chance; the 0.5 boundary itself counts as R-/P-).
bool in_class(double reward, double punish, const std::string& cls)
{
    return (reward > 0.5) == wants_reward(cls) && (punish > 0.5) == wants_punish(cls);
}

double into_half(double x, bool upper)
{
    constexpr double margin = 1e-3;
    return upper ? std::max(x, 0.5 + margin) : std::min(x, 0.5);
}

// A (reward, punish) pair of the type, kept within its class when it names one.
std::pair<double, double> draw_chances(const TrainerType& t, const std::string& cls, Rng& rng)
{
    std::pair<double, double> p;
    for (int attempt = 0; attempt < 1000; ++attempt) {
        p.first = t.reward.sample(rng);
        p.second = t.punish ? t.punish->sample(rng) : p.first;
        if (cls.empty() || in_class(p.first, p.second, cls)) {
            return p;
        }
    }
    // A distribution that almost never falls in its class: keep the draw, moved to the class's edge.
    return {into_half(p.first, wants_reward(cls)), into_half(p.second, wants_punish(cls))};
}

FeedbackStrategy strategy_of(const std::string& name, double reward, double punish, double epsilon)
{
    return FeedbackStrategy{name, 1.0 - reward, 1.0 - punish, epsilon};
}

void check_range(double lo, double hi, const char* what)
{
    if (!(lo >= 0.0) || !(hi >= lo) || !std::isfinite(hi)) {
        throw std::invalid_argument(std::string(what) + ": expected 0 <= min <= max");
    }
}

} // namespace

std::string strategy_class(double mu_plus, double mu_minus)
{
    return std::string(mu_plus < 0.5 ? "R+" : "R-") + "/" + (mu_minus < 0.5 ? "P+" : "P-");
}

bool is_strategy_class(const std::string& name)
{
    return std::find(class_names().begin(), class_names().end(), name) != class_names().end();
}

double SpeedDependence::factor(double interval_ms) const
{
    if (fast_factor == 1.0 || interval_ms >= slow_ms) {
        return 1.0;
    }
    if (interval_ms <= fast_ms || slow_ms <= fast_ms) {
        return fast_factor;
    }
    const double t = (interval_ms - fast_ms) / (slow_ms - fast_ms);
    return fast_factor + t * (1.0 - fast_factor);
}

std::vector<StrategySwitch> TrainerProfile::block_schedule(Rng& rng) const
{
    if (switch_weights.empty()) {
        return {};
    }
    std::vector<double> w;
    for (const auto& [cls, weight] : switch_weights) {
        w.push_back(weight);
    }
    std::discrete_distribution<std::size_t> pick(w.begin(), w.end());
    const std::string& end = switch_weights[pick(rng)].first;
    const std::size_t at = std::uniform_int_distribution<int>(switch_after_min, switch_after_max)(rng);
    if (end == strategy_class) {
        return {};
    }
    return {StrategySwitch{at, switch_strategies.at(end)}};
}

void TrainerPopulation::validate() const
{
    if (types.empty()) {
        throw std::invalid_argument("a trainer population needs at least one type");
    }
    for (const auto& t : types) {
        const std::string at = "type " + (t.name.empty() ? std::string("(unnamed)") : t.name) + ": ";
        if (!(t.share > 0.0) || !std::isfinite(t.share)) {
            throw std::invalid_argument(at + "share must be above 0");
        }
        try {
            t.reward.validate();
            if (t.punish) {
                t.punish->validate();
            }
            if (t.epsilon) {
                t.epsilon->validate();
            }
        } catch (const std::invalid_argument& e) {
            throw std::invalid_argument(at + e.what());
        }
        if (!t.strategy_class.empty() && !is_strategy_class(t.strategy_class)) {
            throw std::invalid_argument(at + "class must be R+/P+, R+/P-, R-/P+ or R-/P-");
        }
        if (!t.punish && !t.strategy_class.empty() && wants_reward(t.strategy_class) != wants_punish(t.strategy_class)) {
            throw std::invalid_argument(at + "a type whose punish chance equals its reward chance cannot be " +
                                        t.strategy_class);
        }
    }
    epsilon.validate();
    if (!(silent.share >= 0.0 && silent.share <= 1.0) || !(silent.factor >= 0.0 && silent.factor <= 1.0)) {
        throw std::invalid_argument("silent: share and factor must lie in [0, 1]");
    }
    if (!(speed.fast_factor >= 0.0 && speed.fast_factor <= 1.0) || !(speed.fast_ms > 0.0) ||
        !(speed.slow_ms >= speed.fast_ms)) {
        throw std::invalid_argument("speed: expected 0 < fast_ms <= slow_ms and fast_factor in [0, 1]");
    }
    for (const auto& [from, row] : drift.rows) {
        if (!is_strategy_class(from)) {
            throw std::invalid_argument("switches: " + from + " is not a strategy class");
        }
        for (const auto& [to, w] : row) {
            if (!is_strategy_class(to) || !(w >= 0.0)) {
                throw std::invalid_argument("switches/" + from + ": expected class names with weights >= 0");
            }
        }
    }
    if (drift.after_min < 0 || drift.after_max < drift.after_min) {
        throw std::invalid_argument("switch_after_steps: expected 0 <= min <= max");
    }
    if (!(delay.shape > 0.0) || !(delay.scale > 0.0)) {
        throw std::invalid_argument("delay: shape and scale must be above 0");
    }
    check_range(delay.low, delay.high, "delay clip");
    if (delay.mean_min.has_value() != delay.mean_max.has_value()) {
        throw std::invalid_argument("delay: mean_seconds needs [min, max]");
    }
    if (delay.mean_min) {
        check_range(*delay.mean_min, *delay.mean_max, "delay mean_seconds");
        if (!(*delay.mean_min > 0.0)) {
            throw std::invalid_argument("delay mean_seconds: the minimum must be above 0");
        }
    }
    if (action_assignment && !(action_assignment->correctness_gain >= -1.0 && action_assignment->correctness_gain <= 1.0)) {
        throw std::invalid_argument("action_assignment: correctness_gain must lie in [-1, 1]");
    }
}

TrainerProfile TrainerPopulation::draw(Rng& rng) const
{
    std::vector<double> shares;
    for (const auto& t : types) {
        shares.push_back(t.share);
    }
    const TrainerType& type = types.at(std::discrete_distribution<std::size_t>(shares.begin(), shares.end())(rng));
    TrainerProfile p;
    p.type = type.name;
    auto [reward, punish] = draw_chances(type, type.strategy_class, rng);
    const double eps = (type.epsilon ? *type.epsilon : epsilon).sample(rng);
    p.silent = std::bernoulli_distribution(silent.share)(rng);
    if (p.silent) {
        reward *= silent.factor;
        punish *= silent.factor;
    }
    p.strategy = strategy_of(type.name, reward, punish, eps);
    p.strategy_class = strategy_class(p.strategy.mu_plus, p.strategy.mu_minus);
    double scale = delay.scale;
    if (delay.mean_min) {
        scale = std::uniform_real_distribution<double>(*delay.mean_min, *delay.mean_max)(rng) / delay.shape;
    }
    p.delay = delay.uniform ? ResponseDelay::uniform(delay.low, delay.high)
                            : ResponseDelay::gamma(delay.shape, scale, delay.low, delay.high);
    p.speed = speed;
    if (const auto row = drift.rows.find(p.strategy_class); row != drift.rows.end()) {
        for (const auto& [to, weight] : row->second) {
            if (weight <= 0.0) {
                continue;
            }
            p.switch_weights.emplace_back(to, weight);
            if (to == p.strategy_class) {
                continue;
            }
            // The trainer's values in the class switched to: that class's type, else its own mirrored.
            const auto other = std::find_if(types.begin(), types.end(), [&](const TrainerType& t) { return t.strategy_class == to; });
            double r = wants_reward(to) == (reward > 0.5) ? reward : 1.0 - reward;
            double q = wants_punish(to) == (punish > 0.5) ? punish : 1.0 - punish;
            if (other != types.end()) {
                std::tie(r, q) = draw_chances(*other, to, rng);
            }
            if (!in_class(r, q, to)) {
                r = into_half(r, wants_reward(to));
                q = into_half(q, wants_punish(to));
            }
            p.switch_strategies[to] = strategy_of(to, r, q, eps);
        }
        p.switch_after_min = drift.after_min;
        p.switch_after_max = drift.after_max;
    }
    if (action_assignment) {
        p.suggest_rate = type.punish ? 0.5 * (reward + punish) : reward;
        p.suggestion_error = std::clamp(eps - action_assignment->correctness_gain, 0.0, 1.0);
    }
    return p;
}

} // namespace clicker::learner::trainers
