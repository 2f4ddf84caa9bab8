// survey: questionnaire items (Likert, single and multiple choice, numbers,
// short and long text), attention checks, and "other" free text; each
// answer is stored in survey_responses with the wording the participant saw.

#include "server/phases/kinds.hpp"
#include "server/phases/simulated_text.hpp"
#include "server/phases/survey_rules.hpp"
#include "server/phases/wording.hpp"

#include <SQLiteCpp/Database.h>
#include <SQLiteCpp/Statement.h>

#include <algorithm>
#include <map>
#include <optional>
#include <random>
#include <set>

namespace clicker::phases {

namespace {

using nlohmann::json;
using study::Checker;
using study::Kind;
using study::Study;

// ---- the study check ----------------------------------------------------------------------

void check_options(Checker& c, const json& item, const std::string& path, std::set<std::string>& values)
{
    const bool multiple = item.value("type", "") == "multiple";
    const json* options = c.field(item, path, "options", Kind::array, "a list of {\"value\", \"label\"}");
    if (!options) {
        return;
    }
    if (options->size() < 2) {
        c.fail(path + "/options", "expected at least 2 options");
    }
    for (std::size_t i = 0; i < options->size(); ++i) {
        const std::string here = path + "/options/" + std::to_string(i);
        const json& o = (*options)[i];
        if (!o.is_object()) {
            c.fail(here, "expected {\"value\", \"label\"}");
            continue;
        }
        const json* v = c.field(o, here, "value", Kind::string, "the stored value (text)");
        c.field(o, here, "label", Kind::string, "the label participants see");
        // "None of these": chosen alone (the page clears the others, the server refuses both).
        const json* exclusive = c.field(o, here, "exclusive", Kind::boolean, "true or false", false);
        if (exclusive && exclusive->get<bool>() && !multiple) {
            c.fail(here + "/exclusive",
                   "only options of a \"multiple\" item can be exclusive (a single choice is one answer anyway)");
        }
        if (v && !values.insert(v->get<std::string>()).second) {
            c.fail(here + "/value", "duplicate option value '" + v->get<std::string>() + "'");
        }
    }
}

// Returns a choice item's values (for a later item's show_if); empty for other types.
std::set<std::string> check_item(Checker& c, const json& item, const std::string& path, const Study& study)
{
    static const std::set<std::string> types{"likert", "single", "multiple", "number", "short_text", "long_text"};
    const json* type = c.field(item, path, "type", Kind::string, "one of likert, single, multiple, number, short_text, long_text");
    c.field(item, path, "label", Kind::string, "the question participants see");
    c.field(item, path, "required", Kind::boolean, "true or false", false);
    if (!type) {
        return {};
    }
    const std::string t = type->get<std::string>();
    if (!types.count(t)) {
        c.fail(path + "/type", "unknown item type '" + t + "'; expected one of likert, single, multiple, number, short_text, long_text");
        return {};
    }
    std::set<std::string> values;
    if (t == "likert") {
        const json* scale = c.field(item, path, "scale", Kind::string, "the name of a scale in /scales", false);
        const json* points = c.field(item, path, "points", Kind::array, "a list of point labels", false);
        if (scale && !study.scales.contains(scale->get<std::string>())) {
            c.fail(path + "/scale", "no scale named '" + scale->get<std::string>() + "' in /scales");
        }
        if (!scale && !points) {
            c.fail(path + "/scale", "missing; expected the name of a scale in /scales (or \"points\")");
        }
        const json& labels = scale && study.scales.contains(scale->get<std::string>())
                                 ? study.scales[scale->get<std::string>()]
                                 : (points ? *points : json::array());
        for (std::size_t i = 1; i <= labels.size(); ++i) {
            values.insert(std::to_string(i));
        }
    } else if (t == "single" || t == "multiple") {
        check_options(c, item, path, values);
        if (const json* other = c.field(item, path, "other", Kind::object, "{\"label\": ...}", false)) {
            c.field(*other, path + "/other", "label", Kind::string, "the label of the free-text option");
            values.insert("other");
        }
    } else if (t == "number") {
        const json* min = c.field(item, path, "min", Kind::number, "the smallest accepted number");
        const json* max = c.field(item, path, "max", Kind::number, "the largest accepted number");
        if (min && max && min->get<double>() > max->get<double>()) {
            c.fail(path + "/max", "expected max >= min");
        }
    } else {
        if (const json* m = c.field(item, path, "max_length", Kind::integer, "a length from 1 to 20000", false)) {
            if (m->get<std::int64_t>() < 1 || m->get<std::int64_t>() > 20000) {
                c.fail(path + "/max_length", "expected a length from 1 to 20000");
            }
        }
    }
    if (const json* check = c.field(item, path, "attention_check", Kind::object, "{\"expect\": value}", false)) {
        const json* expect = c.field(*check, path + "/attention_check", "expect", Kind::string, "the instructed answer's value");
        if (expect && (t == "likert" || t == "single") && !values.count(expect->get<std::string>())) {
            c.fail(path + "/attention_check/expect", "'" + expect->get<std::string>() + "' is not one of the item's values");
        }
        if (t != "likert" && t != "single") {
            c.fail(path + "/attention_check", "attention checks are likert or single-choice items");
        }
    }
    return t == "likert" || t == "single" || t == "multiple" ? values : std::set<std::string>{};
}

void check_survey(Checker& c, const json& p, const std::string& path, const Study& study, std::set<std::string>& files)
{
    c.field(p, path, "title", Kind::string, "the page title");
    check_text_file(c, p, path, "intro", false, files);
    const json* items = c.field(p, path, "items", Kind::array, "a non-empty list of items");
    if (!items) {
        return;
    }
    if (items->empty()) {
        c.fail(path + "/items", "expected a non-empty list of items");
    }
    std::set<std::string> ids;
    std::map<std::string, std::set<std::string>> choices; // earlier choice items' values, for show_if
    for (std::size_t i = 0; i < items->size(); ++i) {
        const std::string here = path + "/items/" + std::to_string(i);
        const json& item = (*items)[i];
        if (!item.is_object()) {
            c.fail(here, "expected an item object");
            continue;
        }
        if (const json* id = c.field(item, here, "id", Kind::string, "an id unique in the survey")) {
            if (!ids.insert(id->get<std::string>()).second) {
                c.fail(here + "/id", "duplicate item id '" + id->get<std::string>() + "'");
            }
        }
        check_show_if(c, item, here, choices);
        auto values = check_item(c, item, here, study);
        if (!values.empty() && item.contains("id") && item["id"].is_string()) {
            choices[item["id"].get<std::string>()] = std::move(values);
        }
    }
}

// ---- the submission -----------------------------------------------------------------------

void validate_items(const json& items, const Study& s, const json& body, study::Submission& out)
{
    const json answers = body.value("answers", json::object());
    const json others = body.value("other", json::object());
    if (!answers.is_object() || !others.is_object()) {
        out.errors.push_back({{"item", ""}, {"message", wording(s, "required")}});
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
        if (!item_asked(item, answers)) {
            // Not shown to the participant (its show_if does not hold): no answer, no row.
            if (v) {
                error(not_asked_problem(s));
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
                error(wording(s, "choose_one"));
                continue;
            }
        } else if (type == "single") {
            if (v && v->is_string() && (values.count(v->get<std::string>()) || (has_other && v->get<std::string>() == "other"))) {
                clean = *v;
            } else if (v) {
                error(wording(s, "choose_one"));
                continue;
            }
            if (clean == "other" && other.empty()) {
                error(wording(s, "required"));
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
                error(wording(s, "choose_one"));
                continue;
            }
            if (clean.is_array() && std::find(clean.begin(), clean.end(), json("other")) != clean.end() && other.empty()) {
                error(wording(s, "required"));
                continue;
            }
        } else if (type == "number") {
            const double min = item.value("min", 0.0);
            const double max = item.value("max", 0.0);
            const std::string range =
                fill(fill(wording(s, "number_range"), "min", number_text(min)), "max", number_text(max));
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
                error(wording(s, "required"));
                continue;
            }
            if (v && v->get<std::string>().size() > max_length) {
                error(fill(wording(s, "too_long"), "max", std::to_string(max_length)));
                continue;
            }
            if (v && !v->get<std::string>().empty()) {
                clean = *v;
            }
        }
        if (type == "single" || type == "multiple") {
            if (const std::string problem = choice_rule_problem(item, clean, s); !problem.empty()) {
                error(problem);
                continue;
            }
        }
        if (required && clean.is_null()) {
            error(wording(s, "required"));
            continue;
        }
        json row{{"item", id}, {"type", type}, {"value", clean}, {"wording", item.value("label", "")}};
        // Free text only where the item offers "other" and it was chosen:
        // anything else the page could not have asked for.
        const bool chose_other = clean == "other" ||
                                 (clean.is_array() && std::find(clean.begin(), clean.end(), json("other")) != clean.end());
        if (has_other && chose_other && !other.empty() && other.size() <= 500) {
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

// ---- the simulated participant ------------------------------------------------------------

void answer_item(const json& item, json& answers, json& other, learner::Rng& rng)
{
    const std::string id = item.value("id", "");
    const std::string type = item.value("type", "");
    const bool required = item.value("required", true);
    if (!item_asked(item, answers)) {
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
        answers[id] = std::to_string(1 + simulated_pick(std::max<std::size_t>(points.size(), 1), rng));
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
        const std::size_t k = simulated_pick(std::max<std::size_t>(n, 1), rng);
        if (k < options.size()) {
            answers[id] = options[k].value("value", "");
        } else {
            answers[id] = "other";
            other[id] = simulated_text(60, rng);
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
            other[id] = simulated_text(60, rng);
        }
        if (chosen.empty() && !options.empty()) {
            chosen.push_back(options[simulated_pick(options.size(), rng)].value("value", ""));
        }
        keep_exclusive_alone(item, chosen);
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
        answers[id] = simulated_text(std::min<std::size_t>(max_length, 400), rng);
    }
}

std::optional<std::string> opt(const std::string& s) { return s.empty() ? std::nullopt : std::optional<std::string>(s); }

void bind_text(SQLite::Statement& st, int i, const std::optional<std::string>& v)
{
    if (v) {
        st.bind(i, *v);
    } else {
        st.bind(i);
    }
}

class Survey final : public study::PhaseKind {
public:
    study::PhaseEnd ends() const override { return study::PhaseEnd::page; }

    void check(const study::ResolvedPhase& phase, const Study& study, Checker& c,
               std::set<std::string>& files) const override
    {
        check_survey(c, phase.params(), phase.source_path, study, files);
    }

    void view(const study::ResolvedPhase&, const study::ViewContext& context, json& v) const override
    {
        for (auto& item : v["params"]["items"]) {
            if (item.value("type", "") == "likert" && item.contains("scale")) {
                item["points"] = context.study.scales[item["scale"].get<std::string>()];
            }
            item.erase("attention_check"); // the page does not need the expected answer
        }
    }

    study::Submission validate(const study::ResolvedPhase& phase, const Study& s, const json& body) const override
    {
        study::Submission out;
        validate_items(phase.params().value("items", json::array()), s, body, out);
        out.ok = out.errors.empty();
        return out;
    }

    void rows(const study::ResolvedPhase& phase, const std::string& participant_id, const json& result, std::int64_t,
              study::Rows& out) const override
    {
        out.push_back([id = participant_id, index = phase.index, result](SQLite::Database& db) {
            SQLite::Statement st(db, "INSERT INTO survey_responses (participant_id, phase_index, item_id, item_type, value, "
                                     "other_text, wording, attention_check, attention_pass) VALUES (?,?,?,?,?,?,?,?,?)");
            for (const auto& row : result.value("items", json::array())) {
                st.reset();
                st.clearBindings();
                st.bind(1, id);
                st.bind(2, index);
                st.bind(3, row.value("item", ""));
                st.bind(4, row.value("type", ""));
                bind_text(st, 5, row["value"].is_null() ? std::nullopt : std::optional<std::string>(row["value"].dump()));
                bind_text(st, 6, opt(row.value("other", "")));
                st.bind(7, row.value("wording", ""));
                st.bind(8, row.value("attention_check", false) ? 1 : 0);
                if (row.contains("attention_pass")) {
                    st.bind(9, row["attention_pass"].get<bool>() ? 1 : 0);
                } else {
                    st.bind(9);
                }
                st.exec();
            }
        });
    }

    json simulated_answer(const json& phase_view, const study::SimulatedReader& reader, learner::Rng& rng) const override
    {
        json answers = json::object();
        json other = json::object();
        for (const auto& item : phase_view.value("params", json::object()).value("items", json::array())) {
            answer_item(item, answers, other, rng);
        }
        return {{"answers", answers},
                {"other", other},
                {"time_on_page_ms", reader.time_on_page_ms},
                {"paste_events", json::array()}};
    }
};

} // namespace

std::shared_ptr<const study::PhaseKind> survey_kind() { return std::make_shared<Survey>(); }

} // namespace clicker::phases
