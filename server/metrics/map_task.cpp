#include "server/metrics/map_task.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <charconv>
#include <optional>
#include <string>

namespace clicker::metrics {

namespace {

std::size_t skip_space(std::string_view t, std::size_t i)
{
    while (i < t.size() && (t[i] == ' ' || t[i] == '\t' || t[i] == '\n' || t[i] == '\r')) {
        ++i;
    }
    return i;
}

MapVerdict verdict(std::optional<double> p, bool other, double best_other)
{
    if (!p) {
        return MapVerdict::unknown;
    }
    if (!other || *p > best_other) {
        return MapVerdict::target;
    }
    return *p == best_other ? MapVerdict::tie : MapVerdict::other;
}

// The flat objects the learners store ({"task":0.25,...}) read without
// building a JSON tree: blocks.csv reads one per step. Returns nullopt (use
// the full parser) for anything else: escapes, nesting, non-numbers.
std::optional<MapVerdict> flat_verdict(std::string_view t, std::string_view target)
{
    std::size_t i = skip_space(t, 0);
    if (i >= t.size() || t[i] != '{') {
        return std::nullopt;
    }
    i = skip_space(t, i + 1);
    std::optional<double> p;
    double best_other = -1.0;
    bool other = false;
    if (i < t.size() && t[i] == '}') {
        ++i;
    } else {
        while (true) {
            if (i >= t.size() || t[i] != '"') {
                return std::nullopt;
            }
            const std::size_t end = t.find('"', i + 1);
            if (end == std::string_view::npos) {
                return std::nullopt;
            }
            const std::string_view key = t.substr(i + 1, end - i - 1);
            if (key.find('\\') != std::string_view::npos) {
                return std::nullopt;
            }
            i = skip_space(t, end + 1);
            if (i >= t.size() || t[i] != ':') {
                return std::nullopt;
            }
            i = skip_space(t, i + 1);
            double value = 0;
            const auto parsed = std::from_chars(t.data() + i, t.data() + t.size(), value);
            if (parsed.ec != std::errc()) {
                return std::nullopt;
            }
            i = skip_space(t, static_cast<std::size_t>(parsed.ptr - t.data()));
            if (key == target) {
                p = value;
            } else {
                best_other = other ? std::max(best_other, value) : value;
                other = true;
            }
            if (i < t.size() && t[i] == ',') {
                i = skip_space(t, i + 1);
                continue;
            }
            if (i < t.size() && t[i] == '}') {
                ++i;
                break;
            }
            return std::nullopt;
        }
    }
    if (skip_space(t, i) != t.size()) {
        return std::nullopt;
    }
    return verdict(p, other, best_other);
}

} // namespace

MapVerdict map_verdict(std::string_view beliefs_json, std::string_view target)
{
    if (const auto fast = flat_verdict(beliefs_json, target)) {
        return *fast;
    }
    const auto beliefs = nlohmann::json::parse(beliefs_json, nullptr, false);
    if (!beliefs.is_object()) {
        return MapVerdict::unknown;
    }
    const auto it = beliefs.find(std::string(target));
    if (it == beliefs.end() || !it->is_number()) {
        return MapVerdict::unknown;
    }
    const double p = it->get<double>();
    bool other = false;
    double best_other = -1.0;
    for (const auto& [task, q] : beliefs.items()) {
        if (task == target) {
            continue;
        }
        if (!q.is_number()) {
            return MapVerdict::other; // an entry that is not a probability: not learned
        }
        best_other = other ? std::max(best_other, q.get<double>()) : q.get<double>();
        other = true;
    }
    return verdict(p, other, best_other);
}

} // namespace clicker::metrics
