#include "server/simulate/population_json.hpp"

#include <cmath>
#include <set>
#include <stdexcept>
#include <tuple>

namespace clicker::simulate {

using nlohmann::json;
namespace lt = learner::trainers;

namespace {

// Thrown inside this file only, with the path of the bad field; read_population turns it into a sentence.
struct Bad {
    std::string message;
};

void known(const json& j, const std::string& at, const std::set<std::string>& keys)
{
    if (!j.is_object()) {
        throw Bad{at + ": expected an object"};
    }
    for (const auto& [k, v] : j.items()) {
        if (!keys.contains(k)) {
            throw Bad{at + "/" + k + ": unknown field"};
        }
    }
}

double number(const json& j, const std::string& at, double lo, double hi)
{
    if (!j.is_number() || !std::isfinite(j.get<double>()) || j.get<double>() < lo || j.get<double>() > hi) {
        throw Bad{at + ": expected a number from " + std::to_string(lo) + " to " + std::to_string(hi)};
    }
    return j.get<double>();
}

// A probability (every trainer the same) or {"mean", "sd"} (Beta across trainers).
lt::RateDistribution rate(const json& j, const std::string& at)
{
    lt::RateDistribution r;
    if (j.is_number()) {
        r = lt::RateDistribution::fixed(number(j, at, 0.0, 1.0));
    } else {
        known(j, at, {"mean", "sd"});
        if (!j.contains("mean")) {
            throw Bad{at + "/mean: missing"};
        }
        r.mean = number(j["mean"], at + "/mean", 0.0, 1.0);
        r.sd = j.contains("sd") ? number(j["sd"], at + "/sd", 0.0, 0.5) : 0.0;
    }
    try {
        r.validate();
    } catch (const std::invalid_argument& e) {
        throw Bad{at + ": " + e.what()};
    }
    return r;
}

std::pair<double, double> range(const json& j, const std::string& at, double hi)
{
    if (!j.is_array() || j.size() != 2) {
        throw Bad{at + ": expected [min, max]"};
    }
    const double a = number(j[0], at + "/0", 0.0, hi);
    const double b = number(j[1], at + "/1", 0.0, hi);
    if (a > b) {
        throw Bad{at + ": min must not exceed max"};
    }
    return {a, b};
}

void read(const json& j, lt::TrainerPopulation& p)
{
    const std::string at = "population";
    known(j, at, {"types", "epsilon", "silent", "delay", "speed", "switches", "action_assignment"});
    if (!j.contains("types") || !j["types"].is_array() || j["types"].empty()) {
        throw Bad{at + "/types: expected a non-empty list of {name, share, reward, punish, epsilon, class}"};
    }
    p.types.clear();
    for (std::size_t i = 0; i < j["types"].size(); ++i) {
        const json& t = j["types"][i];
        const std::string ti = at + "/types/" + std::to_string(i);
        known(t, ti, {"name", "share", "reward", "punish", "epsilon", "class", "note"});
        lt::TrainerType type;
        if (!t.contains("name") || !t["name"].is_string()) {
            throw Bad{ti + "/name: expected a name"};
        }
        type.name = t["name"].get<std::string>();
        type.share = t.contains("share") ? number(t["share"], ti + "/share", 1e-12, 1e12) : 1.0;
        if (!t.contains("reward")) {
            throw Bad{ti + "/reward: missing (P(reward | judged right) = 1 - mu+)"};
        }
        type.reward = rate(t["reward"], ti + "/reward");
        if (t.contains("punish")) {
            type.punish = rate(t["punish"], ti + "/punish");
        }
        if (t.contains("epsilon")) {
            type.epsilon = rate(t["epsilon"], ti + "/epsilon");
        }
        if (t.contains("class")) {
            if (!t["class"].is_string() || !lt::is_strategy_class(t["class"].get<std::string>())) {
                throw Bad{ti + "/class: expected \"R+/P+\", \"R+/P-\", \"R-/P+\" or \"R-/P-\""};
            }
            type.strategy_class = t["class"].get<std::string>();
        }
        p.types.push_back(type);
    }
    if (j.contains("epsilon")) {
        p.epsilon = rate(j["epsilon"], at + "/epsilon");
    }
    if (j.contains("silent")) {
        known(j["silent"], at + "/silent", {"share", "factor"});
        p.silent.share = j["silent"].contains("share") ? number(j["silent"]["share"], at + "/silent/share", 0, 1) : 0.0;
        p.silent.factor = j["silent"].contains("factor") ? number(j["silent"]["factor"], at + "/silent/factor", 0, 1) : p.silent.factor;
    }
    if (j.contains("delay")) {
        const json& d = j["delay"];
        known(d, at + "/delay", {"shape", "scale", "clip", "mean_seconds"});
        p.delay.shape = d.contains("shape") ? number(d["shape"], at + "/delay/shape", 1e-3, 1000) : p.delay.shape;
        p.delay.scale = d.contains("scale") ? number(d["scale"], at + "/delay/scale", 1e-3, 100) : p.delay.scale;
        if (d.contains("clip")) {
            std::tie(p.delay.low, p.delay.high) = range(d["clip"], at + "/delay/clip", 60);
        }
        if (d.contains("mean_seconds")) {
            const auto [lo, hi] = range(d["mean_seconds"], at + "/delay/mean_seconds", 60);
            if (lo <= 0) {
                throw Bad{at + "/delay/mean_seconds: the minimum must be above 0"};
            }
            p.delay.mean_min = lo;
            p.delay.mean_max = hi;
        }
    }
    if (j.contains("speed")) {
        const json& s = j["speed"];
        known(s, at + "/speed", {"fast_ms", "slow_ms", "fast_factor"});
        p.speed.fast_ms = s.contains("fast_ms") ? number(s["fast_ms"], at + "/speed/fast_ms", 1, 60000) : p.speed.fast_ms;
        p.speed.slow_ms = s.contains("slow_ms") ? number(s["slow_ms"], at + "/speed/slow_ms", 1, 60000) : p.speed.slow_ms;
        p.speed.fast_factor =
            s.contains("fast_factor") ? number(s["fast_factor"], at + "/speed/fast_factor", 0, 1) : p.speed.fast_factor;
    }
    if (j.contains("switches")) {
        const json& s = j["switches"];
        known(s, at + "/switches", {"rows", "after_steps", "source"});
        if (s.contains("rows")) {
            known(s["rows"], at + "/switches/rows", {"R+/P+", "R+/P-", "R-/P+", "R-/P-"});
            for (const auto& [from, row] : s["rows"].items()) {
                known(row, at + "/switches/rows/" + from, {"R+/P+", "R+/P-", "R-/P+", "R-/P-"});
                for (const auto& [to, w] : row.items()) {
                    p.drift.rows[from][to] = number(w, at + "/switches/rows/" + from + "/" + to, 0, 1e9);
                }
            }
        }
        if (s.contains("after_steps")) {
            const auto [lo, hi] = range(s["after_steps"], at + "/switches/after_steps", 100000);
            p.drift.after_min = static_cast<int>(lo);
            p.drift.after_max = static_cast<int>(hi);
        }
    }
    if (j.contains("action_assignment")) {
        known(j["action_assignment"], at + "/action_assignment", {"correctness_gain"});
        lt::ActionAssignmentModel a;
        if (j["action_assignment"].contains("correctness_gain")) {
            a.correctness_gain = number(j["action_assignment"]["correctness_gain"], at + "/action_assignment/correctness_gain", -1, 1);
        }
        p.action_assignment = a;
    }
    try {
        p.validate();
    } catch (const std::invalid_argument& e) {
        throw Bad{at + ": " + e.what()};
    }
}

} // namespace

std::string read_population(const json& j, lt::TrainerPopulation& out)
{
    lt::TrainerPopulation p;
    try {
        read(j, p);
    } catch (const Bad& b) {
        return b.message;
    }
    out = std::move(p);
    return {};
}

json rate_json(const lt::RateDistribution& r)
{
    const auto round = [](double x) { return std::round(x * 1e6) / 1e6; };
    return {{"mean", round(r.mean)}, {"sd", round(r.sd)}};
}

json population_json(const lt::TrainerPopulation& p)
{
    json types = json::array();
    for (const auto& t : p.types) {
        json o = {{"name", t.name}, {"share", t.share}, {"reward", rate_json(t.reward)}};
        if (t.punish) {
            o["punish"] = rate_json(*t.punish);
        }
        if (t.epsilon) {
            o["epsilon"] = rate_json(*t.epsilon);
        }
        if (!t.strategy_class.empty()) {
            o["class"] = t.strategy_class;
        }
        types.push_back(std::move(o));
    }
    json out = {{"types", std::move(types)},
                {"epsilon", rate_json(p.epsilon)},
                {"silent", {{"share", p.silent.share}, {"factor", p.silent.factor}}},
                {"delay", {{"shape", p.delay.shape}, {"scale", p.delay.scale}, {"clip", {p.delay.low, p.delay.high}}}},
                {"speed", {{"fast_ms", p.speed.fast_ms}, {"slow_ms", p.speed.slow_ms}, {"fast_factor", p.speed.fast_factor}}}};
    if (p.delay.mean_min) {
        out["delay"]["mean_seconds"] = {*p.delay.mean_min, *p.delay.mean_max};
    }
    if (!p.drift.rows.empty()) {
        out["switches"] = {{"rows", p.drift.rows}, {"after_steps", {p.drift.after_min, p.drift.after_max}}};
    }
    if (p.action_assignment) {
        out["action_assignment"] = {{"correctness_gain", p.action_assignment->correctness_gain}};
    }
    return out;
}

} // namespace clicker::simulate
