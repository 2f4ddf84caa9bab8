#include "server/study/flow_resolver.hpp"

#include "server/study/seeds.hpp"
#include "server/study/study.hpp"
#include "server/study/substitution.hpp"

#include <random>

namespace clicker::study {

namespace {

using nlohmann::json;

json level_scope(const Level& level)
{
    json v = level.values.is_object() ? level.values : json::object();
    v["id"] = level.id;
    return v;
}

class Resolver {
public:
    Resolver(const Study& study, const Cell& cell, std::uint64_t seed, std::vector<StudyError>& errors)
        : study_(study), cell_(cell), seed_(seed), errors_(errors)
    {
        json condition = json::object();
        for (std::size_t f = 0; f < study.design.between.size() && f < cell.levels.size(); ++f) {
            const auto& factor = study.design.between[f];
            const auto& level = factor.levels[static_cast<std::size_t>(cell.levels[f])];
            for (const auto& [k, v] : level.values.items()) {
                condition[k] = v;
            }
            scope_[factor.name] = level_scope(level);
        }
        scope_["condition"] = condition;
    }

    void walk(const json& phases, const std::string& path, const std::string& id_suffix)
    {
        for (std::size_t i = 0; i < phases.size(); ++i) {
            const json& p = phases[i];
            const std::string here = path + "/" + std::to_string(i);
            const std::string type = p.value("type", "");
            if (type == "sequence") {
                expand_sequence(p, here, id_suffix);
                continue;
            }
            ResolvedPhase r;
            r.index = static_cast<int>(flow.phases.size());
            r.type = type;
            r.id = p.value("id", type + "-" + std::to_string(r.index)) + id_suffix;
            r.source_path = here;
            r.shared_params = std::make_shared<const json>(substitute(p, scope_, here, errors_));
            r.seed = derive_seed(seed_, "phase", static_cast<std::uint64_t>(r.index));
            flow.phases.push_back(std::move(r));
        }
    }

    ResolvedFlow flow;

private:
    void expand_sequence(const json& p, const std::string& here, const std::string& id_suffix)
    {
        const std::string over = p.value("over", "");
        int w = -1;
        for (std::size_t k = 0; k < study_.design.within.size(); ++k) {
            if (study_.design.within[k].name == over) {
                w = static_cast<int>(k);
            }
        }
        if (w < 0) {
            errors_.push_back({here + "/over", "no within-subject sequence named '" + over + "' in /design/within"});
            return;
        }
        const auto& seq = study_.design.within[static_cast<std::size_t>(w)];
        const int entry = entries_[here]++;
        std::vector<int> order;
        if (seq.counterbalanced() && static_cast<std::size_t>(w) < cell_.orders.size() &&
            !cell_.orders[static_cast<std::size_t>(w)].empty()) {
            order = cell_.orders[static_cast<std::size_t>(w)];
        } else {
            for (int k = 0; k < static_cast<int>(seq.items.size()); ++k) {
                order.push_back(k);
            }
            if (seq.order == OrderDesign::random) {
                // Fisher-Yates with our own index draw: the same on every platform.
                std::mt19937_64 rng(derive_seed(seed_, "order:" + here, static_cast<std::uint64_t>(entry)));
                for (std::size_t k = order.size(); k > 1; --k) {
                    std::swap(order[k - 1], order[static_cast<std::size_t>(rng() % k)]);
                }
            }
        }
        json names = json::array();
        for (const int k : order) {
            names.push_back(seq.items[static_cast<std::size_t>(k)].id);
        }
        flow.orders.push_back({{"sequence", over}, {"path", here}, {"entry", entry}, {"order", names}});
        const json* inner = p.contains("phases") && p["phases"].is_array() ? &p["phases"] : nullptr;
        if (!inner) {
            return;
        }
        const auto saved = scope_.find(over) == scope_.end() ? json() : scope_[over];
        for (std::size_t pos = 0; pos < order.size(); ++pos) {
            json item = level_scope(seq.items[static_cast<std::size_t>(order[pos])]);
            item["position"] = static_cast<int>(pos + 1);
            item["count"] = static_cast<int>(order.size());
            scope_[over] = item;
            walk(*inner, here + "/phases", id_suffix + "." + std::to_string(pos + 1));
        }
        if (saved.is_null()) {
            scope_.erase(over);
        } else {
            scope_[over] = saved;
        }
    }

    const Study& study_;
    const Cell& cell_;
    std::uint64_t seed_;
    std::vector<StudyError>& errors_;
    Scope scope_;
    std::map<std::string, int> entries_;
};

} // namespace

ResolvedFlow resolve_flow(const Study& study, const Cell& cell, std::uint64_t seed, std::vector<StudyError>& errors)
{
    Resolver r(study, cell, seed, errors);
    if (study.phases.is_array()) {
        r.walk(study.phases, "/phases", "");
    }
    return std::move(r.flow);
}

ResolvedPhase resolve_first_phase(const Study& study, std::uint64_t seed, std::vector<StudyError>& errors)
{
    ResolvedPhase r;
    if (!study.phases.is_array() || study.phases.empty()) {
        return r;
    }
    const json& p = study.phases[0];
    r.type = p.value("type", "");
    r.id = p.value("id", r.type + "-0");
    r.source_path = "/phases/0";
    r.shared_params = std::make_shared<const json>(substitute(p, Scope{}, "/phases/0", errors));
    r.seed = derive_seed(seed, "phase", 0);
    return r;
}

} // namespace clicker::study
