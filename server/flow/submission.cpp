#include "server/flow/submission.hpp"

#include <algorithm>
#include <cmath>
#include <set>

namespace clicker::flow {

namespace {

using nlohmann::json;

std::string text_of(const study::Study& s, const std::string& key) { return s.strings.value(key, key); }

// An optional string (docs/STUDY_FORMAT.md, "Strings") with its English fall-back.
std::string text_or(const study::Study& s, const std::string& key, const std::string& fallback)
{
    const auto it = s.strings.find(key);
    return it != s.strings.end() && it->is_string() && !it->get<std::string>().empty() ? it->get<std::string>() : fallback;
}

std::string fill(std::string t, const std::string& key, const std::string& value)
{
    const auto at = t.find("{" + key + "}");
    if (at != std::string::npos) {
        t.replace(at, key.size() + 2, value);
    }
    return t;
}

std::string number_text(double v)
{
    return v == std::floor(v) ? std::to_string(static_cast<long long>(v)) : std::to_string(v);
}

// Time on page and paste events ride along with text answers (disclosed in the consent).
void common_fields(const json& body, json& result)
{
    if (body.contains("time_on_page_ms") && body["time_on_page_ms"].is_number()) {
        const double t = body["time_on_page_ms"].get<double>();
        if (t >= 0 && t < 1e9) {
            result["time_on_page_ms"] = static_cast<std::int64_t>(t);
        }
    }
    json pastes = json::array();
    if (body.contains("paste_events") && body["paste_events"].is_array()) {
        for (const auto& p : body["paste_events"]) {
            if (pastes.size() >= 200 || !p.is_object()) {
                break;
            }
            const json item = p.value("item", json());
            const json t = p.value("t", json());
            const json length = p.value("length", json());
            if (item.is_string() && item.get<std::string>().size() <= 64 && t.is_number() && length.is_number_integer()) {
                pastes.push_back({{"item", item}, {"t", t}, {"length", length}});
            }
        }
    }
    result["paste_events"] = pastes;
}

// show_if {item, any_of}: the item is asked only while that earlier item's
// answer (a value, or any of a list's) is one of any_of.
bool asked(const json& item, const json& answers)
{
    const auto rule = item.find("show_if");
    if (rule == item.end() || !rule->is_object()) {
        return true;
    }
    const std::string on = rule->value("item", "");
    const json any_of = rule->value("any_of", json::array());
    if (!answers.contains(on)) {
        return false;
    }
    const json& given = answers[on];
    const json list = given.is_array() ? given : json::array({given});
    return std::any_of(list.begin(), list.end(),
                       [&](const json& v) { return std::find(any_of.begin(), any_of.end(), v) != any_of.end(); });
}

// The rules of choice answers beyond their values: an exclusive option
// ("None of these") stands alone, and the "other" text comes only with the
// "other" choice. Returns the problem, or an empty string.
std::string choice_rule_problem(const json& item, const json& clean, const std::string& other, const study::Study& s)
{
    const json chosen = clean.is_array() ? clean : (clean.is_string() ? json::array({clean}) : json::array());
    for (const auto& o : item.value("options", json::array())) {
        const bool picked = std::find(chosen.begin(), chosen.end(), o.value("value", json())) != chosen.end();
        if (o.value("exclusive", false) && picked && chosen.size() > 1) {
            return fill(text_or(s, "exclusive_choice", "\"{option}\" cannot be chosen together with other answers."),
                        "option", o.value("label", ""));
        }
    }
    const bool with_other = std::find(chosen.begin(), chosen.end(), json("other")) != chosen.end();
    if (!other.empty() && !with_other) {
        return fill(text_or(s, "other_without_choice", "A description is kept only with \"{option}\": choose it, or clear the text."),
                    "option", item.contains("other") ? item["other"].value("label", "") : std::string());
    }
    return {};
}

void check_survey(const json& items, const study::Study& s, const json& body, SubmissionCheck& out)
{
    const json answers = body.value("answers", json::object());
    const json others = body.value("other", json::object());
    if (!answers.is_object() || !others.is_object()) {
        out.errors.push_back({{"item", ""}, {"message", text_of(s, "required")}});
        return;
    }
    json stored = json::array();
    for (const auto& item : items) {
        const std::string id = item.value("id", "");
        const std::string type = item.value("type", "");
        const bool required = item.value("required", true);
        const json* v = answers.contains(id) ? &answers[id] : nullptr;
        if (v && v->is_null()) {
            v = nullptr;
        }
        std::string other;
        if (others.contains(id) && others[id].is_string()) {
            other = others[id].get<std::string>();
        }
        auto error = [&](const std::string& message) { out.errors.push_back({{"item", id}, {"message", message}}); };
        if (!asked(item, answers)) {
            // Not shown to the participant (its show_if does not hold): no answer, no row.
            if (v || !other.empty()) {
                error(text_or(s, "not_asked", "This question was not asked: please leave it empty."));
            }
            continue;
        }
        std::set<std::string> values;
        for (const auto& o : item.value("options", json::array())) {
            values.insert(o.value("value", ""));
        }
        const bool has_other = item.contains("other");
        json clean;
        if (type == "likert") {
            const json& points = item.contains("scale") ? s.scales[item["scale"].get<std::string>()] : item["points"];
            if (v && v->is_string()) {
                const std::string a = v->get<std::string>();
                for (std::size_t k = 1; k <= points.size(); ++k) {
                    if (a == std::to_string(k)) {
                        clean = a;
                    }
                }
            }
            if (v && clean.is_null()) {
                error(text_of(s, "choose_one"));
                continue;
            }
        } else if (type == "single") {
            if (v && v->is_string() && (values.count(v->get<std::string>()) || (has_other && v->get<std::string>() == "other"))) {
                clean = *v;
            } else if (v) {
                error(text_of(s, "choose_one"));
                continue;
            }
            if (clean == "other" && other.empty()) {
                error(text_of(s, "required"));
                continue;
            }
        } else if (type == "multiple") {
            if (v && v->is_array()) {
                clean = json::array();
                for (const auto& x : *v) {
                    if (x.is_string() && (values.count(x.get<std::string>()) || (has_other && x == "other"))) {
                        clean.push_back(x);
                    } else {
                        clean = json();
                        break;
                    }
                }
                if (clean.is_array() && clean.empty()) {
                    clean = json();
                }
            }
            if (v && !v->is_array()) {
                error(text_of(s, "choose_one"));
                continue;
            }
            if (clean.is_array() && std::find(clean.begin(), clean.end(), json("other")) != clean.end() && other.empty()) {
                error(text_of(s, "required"));
                continue;
            }
        } else if (type == "number") {
            const double min = item.value("min", 0.0);
            const double max = item.value("max", 0.0);
            const std::string range =
                fill(fill(text_of(s, "number_range"), "min", number_text(min)), "max", number_text(max));
            if (v) {
                if (!v->is_number_integer() || v->get<double>() < min || v->get<double>() > max) {
                    error(range);
                    continue;
                }
                clean = *v;
            }
        } else { // short_text, long_text
            const auto max_length = static_cast<std::size_t>(item.value("max_length", type == "short_text" ? 200 : 5000));
            if (v && !v->is_string()) {
                error(text_of(s, "required"));
                continue;
            }
            if (v && v->get<std::string>().size() > max_length) {
                error(fill(text_of(s, "too_long"), "max", std::to_string(max_length)));
                continue;
            }
            if (v && !v->get<std::string>().empty()) {
                clean = *v;
            }
        }
        if (type == "single" || type == "multiple") {
            if (const std::string problem = choice_rule_problem(item, clean, other, s); !problem.empty()) {
                error(problem);
                continue;
            }
        }
        if (required && clean.is_null()) {
            error(text_of(s, "required"));
            continue;
        }
        json row{{"item", id}, {"type", type}, {"value", clean}, {"wording", item.value("label", "")}};
        if (!other.empty() && other.size() <= 500) {
            row["other"] = other;
        }
        if (item.contains("attention_check")) {
            row["attention_check"] = true;
            row["attention_pass"] = clean.is_string() && clean.get<std::string>() == item["attention_check"].value("expect", "");
        }
        stored.push_back(row);
    }
    out.result["items"] = stored;
}

void check_colour(const json& phase, const json& plates, const json& body, SubmissionCheck& out, const study::Study& s)
{
    const json answers = body.value("answers", json::object());
    if (!answers.is_object()) {
        out.errors.push_back({{"item", ""}, {"message", text_of(s, "choose_one")}});
        return;
    }
    bool control_ok = true;
    int red_green_ok = 0;
    bool colours_ok = true;
    json given = json::object();
    auto answer_of = [&](const json& p) -> std::optional<std::string> {
        const std::string id = p.value("id", "");
        if (!answers.contains(id) || !answers[id].is_string()) {
            out.errors.push_back({{"item", id}, {"message", text_of(s, "choose_one")}});
            return std::nullopt;
        }
        const std::string a = answers[id].get<std::string>();
        const auto& choices = p["choices"];
        if (std::find(choices.begin(), choices.end(), json(a)) == choices.end()) {
            out.errors.push_back({{"item", id}, {"message", text_of(s, "choose_one")}});
            return std::nullopt;
        }
        given[id] = a;
        return a;
    };
    for (const auto& p : plates.value("plates", json::array())) {
        const auto a = answer_of(p);
        const bool right = a && *a == p.value("answer", "");
        if (p.value("kind", "") == "control") {
            control_ok = right;
        } else if (right) {
            ++red_green_ok;
        }
    }
    for (const auto& sw : plates.value("swatches", json::array())) {
        const auto a = answer_of(sw);
        colours_ok = colours_ok && a && *a == sw.value("answer", "");
    }
    if (!out.errors.empty()) {
        return;
    }
    const json pass = phase.value("pass", json::object());
    const bool passed = (!pass.value("control", true) || control_ok) &&
                        red_green_ok >= pass.value("red_green_correct", 0) &&
                        (!pass.value("task_colours", true) || colours_ok);
    out.result = {{"answers", given},
                  {"passed", passed},
                  {"control_correct", control_ok},
                  {"red_green_correct", red_green_ok},
                  {"task_colours_correct", colours_ok}};
    out.outcome = passed ? "next" : "screened_out";
}

} // namespace

SubmissionCheck check_submission(const study::ResolvedPhase& phase, const study::Study& study, const json& body,
                                 const json& plates)
{
    SubmissionCheck out;
    const json& p = phase.params;
    if (!body.is_object()) {
        out.errors.push_back({{"item", ""}, {"message", text_of(study, "required")}});
        return out;
    }
    if (phase.type == "consent") {
        if (!body.contains("agree") || !body["agree"].is_boolean()) {
            out.errors.push_back({{"item", "agree"}, {"message", text_of(study, "choose_one")}});
            return out;
        }
        out.result = {{"agree", body["agree"]}, {"version", p.value("version", "")}};
        out.outcome = body["agree"].get<bool>() ? "next" : "declined";
    } else if (phase.type == "instructions") {
        out.result = json::object();
    } else if (phase.type == "survey") {
        check_survey(p.value("items", json::array()), study, body, out);
    } else if (phase.type == "prompt") {
        const json text = body.value("text", json());
        const bool required = p.value("required", true);
        const auto max_length = static_cast<std::size_t>(p.value("max_length", 5000));
        if (!text.is_string() && !text.is_null()) {
            out.errors.push_back({{"item", "text"}, {"message", text_of(study, "required")}});
        } else if (required && (text.is_null() || text.get<std::string>().empty())) {
            out.errors.push_back({{"item", "text"}, {"message", text_of(study, "required")}});
        } else if (text.is_string() && text.get<std::string>().size() > max_length) {
            out.errors.push_back({{"item", "text"}, {"message", fill(text_of(study, "too_long"), "max", std::to_string(max_length))}});
        } else {
            out.result = {{"text", text}, {"question", p.value("question", "")}};
        }
    } else if (phase.type == "colour_vision") {
        check_colour(p, plates, body, out, study);
    } else {
        out.errors.push_back({{"item", ""}, {"message", "this phase is not submitted from the page"}});
        return out;
    }
    if (out.errors.empty()) {
        common_fields(body, out.result);
        out.ok = true;
    }
    return out;
}

} // namespace clicker::flow
