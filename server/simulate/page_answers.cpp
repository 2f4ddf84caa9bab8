#include "server/simulate/page_answers.hpp"

#include <algorithm>
#include <array>
#include <random>
#include <string>

namespace clicker::simulate {

using nlohmann::json;

namespace {

std::size_t pick(std::size_t n, learner::Rng& rng) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng); }

std::string some_text(std::size_t max_length, learner::Rng& rng)
{
    static constexpr std::array<const char*, 12> words{"I",    "rewarded", "the",  "dog",   "when", "it",
                                                       "moved", "towards",  "room", "and",   "punished", "otherwise"};
    std::string out = "(simulated)";
    const std::size_t n = 3 + pick(20, rng);
    for (std::size_t i = 0; i < n; ++i) {
        const std::string w = words[pick(words.size(), rng)];
        if (out.size() + 1 + w.size() > max_length) {
            break;
        }
        out += " " + w;
    }
    return out.substr(0, max_length);
}

// Whether the page shows the item (show_if: an earlier answer is one of any_of).
bool shown(const json& item, const json& answers)
{
    if (!item.contains("show_if")) {
        return true;
    }
    const json& rule = item["show_if"];
    const std::string on = rule.value("item", "");
    if (!answers.contains(on)) {
        return false;
    }
    const json any_of = rule.value("any_of", json::array());
    const json given = answers[on].is_array() ? answers[on] : json::array({answers[on]});
    for (const auto& v : given) {
        if (std::find(any_of.begin(), any_of.end(), v) != any_of.end()) {
            return true;
        }
    }
    return false;
}

void answer_item(const json& item, json& answers, json& other, learner::Rng& rng)
{
    const std::string id = item.value("id", "");
    const std::string type = item.value("type", "");
    const bool required = item.value("required", true);
    if (!shown(item, answers)) {
        return; // the page hides it, so nobody answers it
    }
    // Optional items are left out now and then, as people do.
    if (!required && std::bernoulli_distribution(0.5)(rng)) {
        return;
    }
    const json options = item.value("options", json::array());
    const bool has_other = item.contains("other");
    if (type == "likert") {
        const json points = item.value("points", json::array());
        answers[id] = std::to_string(1 + pick(std::max<std::size_t>(points.size(), 1), rng));
        // An attentive reader follows an instructed item ("please select \"Agree\""):
        // the point whose label the wording quotes.
        const std::string label = item.value("label", "");
        for (std::size_t k = 0; k < points.size(); ++k) {
            if (points[k].is_string() && label.find("\"" + points[k].get<std::string>() + "\"") != std::string::npos) {
                answers[id] = std::to_string(k + 1);
            }
        }
    } else if (type == "single") {
        const std::size_t n = options.size() + (has_other ? 1 : 0);
        const std::size_t k = pick(std::max<std::size_t>(n, 1), rng);
        if (k < options.size()) {
            answers[id] = options[k].value("value", "");
        } else {
            answers[id] = "other";
            other[id] = some_text(60, rng);
        }
    } else if (type == "multiple") {
        json chosen = json::array();
        for (const auto& o : options) {
            if (std::bernoulli_distribution(0.4)(rng)) {
                chosen.push_back(o.value("value", ""));
            }
        }
        if (has_other && std::bernoulli_distribution(0.1)(rng)) {
            chosen.push_back("other");
            other[id] = some_text(60, rng);
        }
        if (chosen.empty() && !options.empty()) {
            chosen.push_back(options[pick(options.size(), rng)].value("value", ""));
        }
        // The page unticks the others when an exclusive one ("None of these")
        // is ticked last, and that one when another is: keep what is left.
        for (const auto& o : options) {
            const json value = o.value("value", "");
            if (o.value("exclusive", false) && chosen.size() > 1 &&
                std::find(chosen.begin(), chosen.end(), value) != chosen.end()) {
                chosen.erase(std::remove(chosen.begin(), chosen.end(), value), chosen.end());
            }
        }
        if (std::find(chosen.begin(), chosen.end(), json("other")) == chosen.end()) {
            other.erase(id);
        }
        answers[id] = chosen;
    } else if (type == "number") {
        const auto min = static_cast<std::int64_t>(item.value("min", 0.0));
        const auto max = static_cast<std::int64_t>(item.value("max", 0.0));
        answers[id] = std::uniform_int_distribution<std::int64_t>(min, std::max(min, max))(rng);
    } else { // short_text, long_text
        const auto max_length = static_cast<std::size_t>(item.value("max_length", type == "short_text" ? 200 : 5000));
        answers[id] = some_text(std::min<std::size_t>(max_length, 400), rng);
    }
}

json colour_answers(const json& phase, bool sees, learner::Rng& rng)
{
    json answers = json::object();
    const json plates = phase.value("params", json::object()).value("plates", json::object());
    for (const auto& p : plates.value("plates", json::array())) {
        const json choices = p.value("choices", json::array());
        std::string a = std::to_string(p.value("digit", -1));
        // Someone who cannot see the red-green figures answers "nothing" or guesses.
        if (!sees && p.value("kind", "") != "control" && !choices.empty()) {
            a = choices[pick(choices.size(), rng)].get<std::string>();
        }
        answers[p.value("id", "")] = a;
    }
    const json colours = phase.value("params", json::object()).value("task_colours", json::array());
    for (const auto& s : plates.value("swatches", json::array())) {
        std::string a = "nothing";
        for (const auto& c : colours) {
            if (c.value("rgb", "") == s.value("rgb", "")) {
                a = c.value("value", "");
            }
        }
        answers[s.value("id", "")] = a;
    }
    return answers;
}

} // namespace

json answer_phase(const json& phase, const PageChoices& choices, learner::Rng& rng)
{
    const std::string type = phase.value("type", "");
    const json params = phase.value("params", json::object());
    json body = json::object();
    if (type == "consent") {
        body["agree"] = choices.agree;
    } else if (type == "survey") {
        json answers = json::object();
        json other = json::object();
        for (const auto& item : params.value("items", json::array())) {
            answer_item(item, answers, other, rng);
        }
        body["answers"] = answers;
        body["other"] = other;
    } else if (type == "prompt") {
        if (params.value("required", true) || std::bernoulli_distribution(0.5)(rng)) {
            body["text"] = some_text(static_cast<std::size_t>(params.value("max_length", 5000)), rng);
        }
    } else if (type == "colour_vision") {
        body["answers"] = colour_answers(phase, choices.sees_colours, rng);
    }
    if (type == "survey" || type == "prompt") {
        body["time_on_page_ms"] = choices.time_on_page_ms;
        body["paste_events"] = json::array();
    }
    if (phase.contains("attempt")) {
        body["attempt"] = phase["attempt"];
    }
    return body;
}

} // namespace clicker::simulate
