#include "server/phases/survey_rules.hpp"

#include "server/phases/wording.hpp"

#include <algorithm>

namespace clicker::phases {

using nlohmann::json;
using study::Kind;

namespace {

// An optional string of the study with its English fall-back (these three
// messages are new, so older study folders do not have them).
std::string wording_or(const study::Study& s, const std::string& key, const std::string& fallback)
{
    const auto it = s.strings.find(key);
    return it != s.strings.end() && it->is_string() && !it->get<std::string>().empty() ? it->get<std::string>()
                                                                                         : fallback;
}

json as_list(const json& v) { return v.is_array() ? v : (v.is_null() ? json::array() : json::array({v})); }

} // namespace

bool item_asked(const json& item, const json& answers)
{
    const auto rule = item.find("show_if");
    if (rule == item.end() || !rule->is_object()) {
        return true;
    }
    const std::string on = rule->value("item", "");
    const json any_of = rule->value("any_of", json::array());
    if (!answers.is_object() || !answers.contains(on)) {
        return false;
    }
    const json given = as_list(answers[on]);
    return std::any_of(given.begin(), given.end(),
                       [&](const json& v) { return std::find(any_of.begin(), any_of.end(), v) != any_of.end(); });
}

void check_show_if(study::Checker& c, const json& item, const std::string& path,
                   const std::map<std::string, std::set<std::string>>& earlier)
{
    const json* rule = c.field(item, path, "show_if", Kind::object, "{\"item\": id, \"any_of\": [values]}", false);
    if (!rule) {
        return;
    }
    const std::string here = path + "/show_if";
    const json* on = c.field(*rule, here, "item", Kind::string, "the id of an earlier choice item on this page");
    const json* any_of = c.field(*rule, here, "any_of", Kind::array, "the answers of that item that show this one");
    const auto it = on ? earlier.find(on->get<std::string>()) : earlier.end();
    if (on && it == earlier.end()) {
        c.fail(here + "/item", "expected the id of an earlier likert, single or multiple item on this page");
        return;
    }
    if (any_of && it != earlier.end()) {
        if (any_of->empty()) {
            c.fail(here + "/any_of", "expected at least one answer");
        }
        for (std::size_t i = 0; i < any_of->size(); ++i) {
            const json& v = (*any_of)[i];
            if (!v.is_string() || !it->second.contains(v.get<std::string>())) {
                c.fail(here + "/any_of/" + std::to_string(i), "expected one of the values of '" + it->first + "'");
            }
        }
    }
}

std::string choice_rule_problem(const json& item, const json& clean, const study::Study& s)
{
    const json chosen = clean.is_string() || clean.is_array() ? as_list(clean) : json::array();
    for (const auto& o : item.value("options", json::array())) {
        const bool picked = std::find(chosen.begin(), chosen.end(), o.value("value", json())) != chosen.end();
        if (o.value("exclusive", false) && picked && chosen.size() > 1) {
            return fill(wording_or(s, "exclusive_choice", "\"{option}\" cannot be chosen together with other answers."),
                        "option", o.value("label", ""));
        }
    }
    return {};
}

std::string not_asked_problem(const study::Study& s)
{
    return wording_or(s, "not_asked", "This question was not asked: please leave it empty.");
}

void keep_exclusive_alone(const json& item, json& chosen)
{
    for (const auto& o : item.value("options", json::array())) {
        const json value = o.value("value", "");
        if (o.value("exclusive", false) && chosen.size() > 1 &&
            std::find(chosen.begin(), chosen.end(), value) != chosen.end()) {
            chosen.erase(std::remove(chosen.begin(), chosen.end(), value), chosen.end());
        }
    }
}

} // namespace clicker::phases
