// colour_vision: the colour-vision screening (server/phases/colour_plates.hpp
// draws the plates from the phase seed): read each plate, name each task
// colour. Failing the pass rule ends in "screened_out"; the plates and the
// answers are stored in screenings.

#include "server/phases/colour_plates.hpp"
#include "server/phases/kinds.hpp"
#include "server/phases/plate_reader.hpp"
#include "server/phases/simulated_text.hpp"
#include "server/phases/wording.hpp"

#include <SQLiteCpp/Database.h>
#include <SQLiteCpp/Statement.h>

#include <algorithm>
#include <optional>
#include <regex>

namespace clicker::phases {

namespace {

using nlohmann::json;
using study::Checker;
using study::Kind;

bool is_colour(const std::string& s) { return std::regex_match(s, std::regex("#[0-9a-fA-F]{6}")); }

json plates_for(const study::ResolvedPhase& phase)
{
    const json& p = phase.params();
    return generate_plates(phase.seed, p.value("red_green_plates", 1), p.value("task_colours", json::array()));
}

void check_colour_vision(Checker& c, const json& p, const std::string& path)
{
    for (const char* key : {"plate_question", "nothing_label", "colour_question", "plate_label"}) {
        c.field(p, path, key, Kind::string, "text participants see");
    }
    if (const json* n = c.field(p, path, "red_green_plates", Kind::integer, "a number of plates from 1 to 12")) {
        if (n->get<std::int64_t>() < 1 || n->get<std::int64_t>() > 12) {
            c.fail(path + "/red_green_plates", "expected a number of plates from 1 to 12");
        }
    }
    const json* colours = c.field(p, path, "task_colours", Kind::array, "the task's colours: [{\"value\", \"label\", \"rgb\"}]");
    if (colours) {
        if (colours->size() < 2) {
            c.fail(path + "/task_colours", "expected at least 2 colours");
        }
        for (std::size_t i = 0; i < colours->size(); ++i) {
            const std::string here = path + "/task_colours/" + std::to_string(i);
            const json& col = (*colours)[i];
            if (!col.is_object()) {
                c.fail(here, "expected {\"value\", \"label\", \"rgb\"}");
                continue;
            }
            c.field(col, here, "value", Kind::string, "the colour's id");
            c.field(col, here, "label", Kind::string, "the colour's name participants see");
            if (const json* rgb = c.field(col, here, "rgb", Kind::string, "a colour #rrggbb")) {
                if (!is_colour(rgb->get<std::string>())) {
                    c.fail(here + "/rgb", "expected a colour #rrggbb");
                }
            }
        }
    }
    if (const json* pass = c.field(p, path, "pass", Kind::object, "the pass rule object")) {
        if (const json* k = c.field(*pass, path + "/pass", "red_green_correct", Kind::integer, "how many red-green plates must be right")) {
            const auto want = k->get<std::int64_t>();
            const auto have = p.value("red_green_plates", 0);
            if (want < 0 || want > have) {
                c.fail(path + "/pass/red_green_correct", "expected 0 to red_green_plates");
            }
        }
        c.field(*pass, path + "/pass", "control", Kind::boolean, "whether the control plate must be right", false);
        c.field(*pass, path + "/pass", "task_colours", Kind::boolean, "whether every task colour must be named", false);
    }
}

void validate_answers(const json& phase, const json& plates, const json& body, study::Submission& out, const study::Study& s)
{
    const json answers = body.value("answers", json::object());
    if (!answers.is_object()) {
        out.errors.push_back({{"item", ""}, {"message", wording(s, "choose_one")}});
        return;
    }
    bool control_ok = true;
    int red_green_ok = 0;
    bool colours_ok = true;
    json given = json::object();
    auto answer_of = [&](const json& p) -> std::optional<std::string> {
        const std::string id = p.value("id", "");
        if (!answers.contains(id) || !answers[id].is_string()) {
            out.errors.push_back({{"item", id}, {"message", wording(s, "choose_one")}});
            return std::nullopt;
        }
        const std::string a = answers[id].get<std::string>();
        const auto& choices = p["choices"];
        if (std::find(choices.begin(), choices.end(), json(a)) == choices.end()) {
            out.errors.push_back({{"item", id}, {"message", wording(s, "choose_one")}});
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
    out.outcome = passed ? study::PhaseOutcome::next : study::PhaseOutcome::screened_out;
}

json colour_answers(const json& phase, bool sees, learner::Rng& rng)
{
    json answers = json::object();
    const json plates = phase.value("params", json::object()).value("plates", json::object());
    for (const auto& p : plates.value("plates", json::array())) {
        const json choices = p.value("choices", json::array());
        // The page is not told the digit: the simulated eye reads the dots.
        const auto seen = read_plate(p);
        std::string a = seen ? std::to_string(*seen) : std::string("nothing");
        // Someone who cannot see the red-green figures answers "nothing" or guesses.
        if (!sees && p.value("kind", "") != "control" && !choices.empty()) {
            a = choices[simulated_pick(choices.size(), rng)].get<std::string>();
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

class ColourVision final : public study::PhaseKind {
public:
    study::PhaseEnd ends() const override { return study::PhaseEnd::page; }
    std::vector<std::string> required_outcomes() const override { return {"screened_out"}; }

    void check(const study::ResolvedPhase& phase, const study::Study&, Checker& c,
               std::set<std::string>& files) const override
    {
        check_colour_vision(c, phase.params(), phase.source_path);
        c.field(phase.params(), phase.source_path, "title", Kind::string, "the page title");
        check_text_file(c, phase.params(), phase.source_path, "intro", false, files);
    }

    void view(const study::ResolvedPhase& phase, const study::ViewContext&, json& v) const override
    {
        v["params"]["plates"] = public_plates(plates_for(phase));
    }

    study::Submission validate(const study::ResolvedPhase& phase, const study::Study& s, const json& body) const override
    {
        study::Submission out;
        validate_answers(phase.params(), plates_for(phase), body, out, s);
        out.ok = out.errors.empty();
        return out;
    }

    void rows(const study::ResolvedPhase& phase, const std::string& participant_id, const json& result, std::int64_t,
              study::Rows& out) const override
    {
        out.push_back([id = participant_id, index = phase.index, result, plates = plates_for(phase)](SQLite::Database& db) {
            SQLite::Statement st(db, "INSERT INTO screenings (participant_id, phase_index, kind, passed, plates, answers) "
                                     "VALUES (?,?,'colour_vision',?,?,?)");
            st.bind(1, id);
            st.bind(2, index);
            st.bind(3, result.value("passed", false) ? 1 : 0);
            st.bind(4, plates.dump());
            st.bind(5, result.value("answers", json::object()).dump());
            st.exec();
        });
    }

    json simulated_answer(const json& phase_view, const study::SimulatedReader& reader, learner::Rng& rng) const override
    {
        return {{"answers", colour_answers(phase_view, reader.sees_colours, rng)}};
    }
};

} // namespace

std::shared_ptr<const study::PhaseKind> colour_vision_kind() { return std::make_shared<ColourVision>(); }

} // namespace clicker::phases
