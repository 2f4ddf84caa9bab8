#include "server/simulate/simulation_config.hpp"

#include "server/simulate/population_json.hpp"

#include <algorithm>
#include <fstream>

namespace clicker::simulate {

using nlohmann::json;

TrainerConfig default_trainers()
{
    TrainerConfig t;
    t.strategies = {{{"balanced", 0.75, 0.75, 0.1}, 0.32},
                    {{"R+/P-", 0.75, 0.85, 0.1}, 0.36},
                    {{"R-/P+", 0.85, 0.75, 0.1}, 0.32}};
    return t;
}

namespace {

bool probability(const json& j, const char* key, double& out, std::string& error)
{
    if (!j.contains(key)) {
        return true;
    }
    if (!j[key].is_number() || j[key].get<double>() < 0.0 || j[key].get<double>() > 1.0) {
        error = std::string(key) + ": expected a probability from 0 to 1";
        return false;
    }
    out = j[key].get<double>();
    return true;
}

bool positive(const json& j, const char* key, double& out, std::string& error, bool zero_ok = false)
{
    if (!j.contains(key)) {
        return true;
    }
    if (!j[key].is_number() || j[key].get<double>() < 0.0 || (!zero_ok && j[key].get<double>() == 0.0)) {
        error = std::string(key) + (zero_ok ? ": expected a number >= 0" : ": expected a number > 0");
        return false;
    }
    out = j[key].get<double>();
    return true;
}

bool whole(const json& j, const char* key, int& out, int min, int max, std::string& error)
{
    if (!j.contains(key)) {
        return true;
    }
    if (!j[key].is_number_integer() || j[key].get<int>() < min || j[key].get<int>() > max) {
        error = std::string(key) + ": expected a whole number from " + std::to_string(min) + " to " + std::to_string(max);
        return false;
    }
    out = j[key].get<int>();
    return true;
}

bool seconds_range(const json& j, const char* key, double& low, double& high, std::string& error)
{
    if (!j.contains(key)) {
        return true;
    }
    const json& p = j[key];
    if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number() || p[0].get<double>() < 0 ||
        p[0].get<double>() > p[1].get<double>()) {
        error = std::string(key) + ": expected [min, max] seconds";
        return false;
    }
    low = p[0].get<double>();
    high = p[1].get<double>();
    return true;
}

std::string apply_action_assignment(const json& j, ActionAssignmentConfig& a)
{
    for (const auto& [k, v] : j.items()) {
        if (k != "error_rate" && k != "suggest_rate" && k != "practice_error_rate" && k != "input_seconds") {
            return k + ": unknown field";
        }
    }
    std::string e;
    if (!probability(j, "error_rate", a.error_rate, e) || !probability(j, "suggest_rate", a.suggest_rate, e) ||
        !probability(j, "practice_error_rate", a.practice_error_rate, e) ||
        !seconds_range(j, "input_seconds", a.input_seconds_min, a.input_seconds_max, e)) {
        return e;
    }
    // Seven right answers in a row must be possible, or the practice never ends.
    if (a.practice_error_rate >= 1.0) {
        return "practice_error_rate: must be below 1, or the practice can never be passed";
    }
    return {};
}

} // namespace

std::string apply_trainer_json(const json& j, TrainerConfig& t)
{
    if (!j.is_object()) {
        return "expected a JSON object";
    }
    static const std::vector<std::string> known{"strategies", "delay", "screening_pass", "verification_pass",
                                                "decline_consent", "key_presses", "finish_after_goal_steps", "patience_steps", "page_seconds",
                                                "arrival_seconds", "finish_after_correct_steps", "action_assignment",
                                                "population", "compare", "source"};
    for (const auto& [k, v] : j.items()) {
        if (std::find(known.begin(), known.end(), k) == known.end()) {
            return k + ": unknown field";
        }
    }
    std::string e;
    if (j.contains("strategies") && j.contains("population")) {
        return "strategies: give either a fixed mix (strategies) or a population, not both";
    }
    if (j.contains("population")) {
        learner::trainers::TrainerPopulation p;
        if (e = read_population(j["population"], p); !e.empty()) {
            return e;
        }
        t.population = std::move(p);
    }
    if (j.contains("compare")) {
        if (!j["compare"].is_array()) {
            return "compare: expected a list of the paper's numbers (docs/SIMULATE.md)";
        }
        t.compare = j["compare"];
    }
    if (j.contains("source") && !j["source"].is_string() && !j["source"].is_object()) {
        return "source: expected a sentence or an object saying where the numbers come from";
    }
    if (j.contains("strategies")) {
        t.population.reset();
        const json& s = j["strategies"];
        if (!s.is_array() || s.empty()) {
            return "strategies: expected a non-empty list of {name, mu_plus, mu_minus, epsilon, weight}";
        }
        t.strategies.clear();
        for (std::size_t i = 0; i < s.size(); ++i) {
            const std::string at = "strategies/" + std::to_string(i) + "/";
            if (!s[i].is_object() || !s[i].contains("name") || !s[i]["name"].is_string()) {
                return at + "name: expected a name";
            }
            StrategyShare share;
            share.strategy.name = s[i]["name"].get<std::string>();
            if (!probability(s[i], "mu_plus", share.strategy.mu_plus, e) ||
                !probability(s[i], "mu_minus", share.strategy.mu_minus, e) ||
                !probability(s[i], "epsilon", share.strategy.epsilon, e) || !positive(s[i], "weight", share.weight, e)) {
                return at + e;
            }
            t.strategies.push_back(share);
        }
    }
    if (j.contains("delay")) {
        const json& d = j["delay"];
        if (!d.is_object()) {
            return "delay: expected {distribution, shape, scale, low, high}";
        }
        if (d.contains("distribution")) {
            if (d["distribution"] != "gamma" && d["distribution"] != "uniform") {
                return "delay/distribution: expected \"gamma\" or \"uniform\"";
            }
            t.delay.distribution = d["distribution"].get<std::string>();
        }
        if (!positive(d, "shape", t.delay.shape, e) || !positive(d, "scale", t.delay.scale, e) ||
            !positive(d, "low", t.delay.low, e, true) || !positive(d, "high", t.delay.high, e, true)) {
            return "delay/" + e;
        }
        if (t.delay.low > t.delay.high) {
            return "delay: low must not exceed high";
        }
    }
    if (!probability(j, "screening_pass", t.screening_pass, e) || !probability(j, "verification_pass", t.verification_pass, e) ||
        !probability(j, "decline_consent", t.decline_consent, e) || !probability(j, "key_presses", t.key_presses, e) ||
        !whole(j, "finish_after_goal_steps", t.finish_after_goal_steps, 0, 1000, e) ||
        !whole(j, "patience_steps", t.patience_steps, 1, 100000, e) ||
        !whole(j, "finish_after_correct_steps", t.finish_after_correct_steps, 1, 1000, e) ||
        !positive(j, "arrival_seconds", t.arrival_seconds, e, true)) {
        return e;
    }
    if (j.contains("action_assignment")) {
        if (!j["action_assignment"].is_object()) {
            return "action_assignment: expected {error_rate, suggest_rate, practice_error_rate, input_seconds}";
        }
        if (e = apply_action_assignment(j["action_assignment"], t.action_assignment); !e.empty()) {
            return "action_assignment/" + e;
        }
    }
    if (!seconds_range(j, "page_seconds", t.page_seconds_min, t.page_seconds_max, e)) {
        return e;
    }
    return {};
}

learner::trainers::TrainerPopulation effective_population(const TrainerConfig& t)
{
    if (t.population) {
        return *t.population;
    }
    learner::trainers::TrainerPopulation p;
    for (const auto& s : t.strategies) {
        learner::trainers::TrainerType type;
        type.name = s.strategy.name;
        type.share = s.weight;
        type.reward = learner::trainers::RateDistribution::fixed(1.0 - s.strategy.mu_plus);
        type.punish = learner::trainers::RateDistribution::fixed(1.0 - s.strategy.mu_minus);
        type.epsilon = learner::trainers::RateDistribution::fixed(s.strategy.epsilon);
        p.types.push_back(type);
    }
    p.delay.uniform = t.delay.distribution == "uniform";
    p.delay.shape = t.delay.shape;
    p.delay.scale = t.delay.scale;
    p.delay.low = t.delay.low;
    p.delay.high = t.delay.high;
    return p;
}

std::string apply_trainer_file(const std::filesystem::path& file, TrainerConfig& base)
{
    std::ifstream in(file);
    if (!in) {
        return "cannot read " + file.string();
    }
    const auto j = json::parse(in, nullptr, false);
    if (j.is_discarded()) {
        return file.string() + ": not valid JSON";
    }
    if (std::string e = apply_trainer_json(j, base); !e.empty()) {
        return file.string() + ": " + e;
    }
    return {};
}

std::string apply_study_trainers(const std::filesystem::path& study_dir, TrainerConfig& base, bool& found)
{
    const auto file = study_dir / "simulation.json";
    std::error_code ec;
    found = std::filesystem::is_regular_file(file, ec);
    return found ? apply_trainer_file(file, base) : std::string();
}

} // namespace clicker::simulate
