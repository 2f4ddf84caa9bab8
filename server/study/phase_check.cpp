#include "server/study/phase_check.hpp"

#include "server/practice/practice_check.hpp"
#include "server/study/study.hpp"

#if __has_include("server/session/block_check.hpp")
#include "server/session/block_check.hpp"
#define CLICKER_HAS_BLOCK_CHECK 1
#endif

#include <regex>

namespace clicker::study {

namespace {

using nlohmann::json;

void text_file(Checker& c, const json& obj, const std::string& path, const std::string& key, bool required,
               std::set<std::string>& files)
{
    if (const json* f = c.field(obj, path, key, Kind::string, "a text file in the study folder", required)) {
        files.insert(f->get<std::string>());
    }
}

bool is_colour(const std::string& s) { return std::regex_match(s, std::regex("#[0-9a-fA-F]{6}")); }

void check_options(Checker& c, const json& item, const std::string& path, std::set<std::string>& values)
{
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
        if (v && !values.insert(v->get<std::string>()).second) {
            c.fail(here + "/value", "duplicate option value '" + v->get<std::string>() + "'");
        }
    }
}

void check_item(Checker& c, const json& item, const std::string& path, const Study& study)
{
    static const std::set<std::string> types{"likert", "single", "multiple", "number", "short_text", "long_text"};
    const json* type = c.field(item, path, "type", Kind::string, "one of likert, single, multiple, number, short_text, long_text");
    c.field(item, path, "label", Kind::string, "the question participants see");
    c.field(item, path, "required", Kind::boolean, "true or false", false);
    if (!type) {
        return;
    }
    const std::string t = type->get<std::string>();
    if (!types.count(t)) {
        c.fail(path + "/type", "unknown item type '" + t + "'; expected one of likert, single, multiple, number, short_text, long_text");
        return;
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
}

void check_survey(Checker& c, const json& p, const std::string& path, const Study& study, std::set<std::string>& files)
{
    c.field(p, path, "title", Kind::string, "the page title");
    text_file(c, p, path, "intro", false, files);
    const json* items = c.field(p, path, "items", Kind::array, "a non-empty list of items");
    if (!items) {
        return;
    }
    if (items->empty()) {
        c.fail(path + "/items", "expected a non-empty list of items");
    }
    std::set<std::string> ids;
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
        check_item(c, item, here, study);
    }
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

void check_block(Checker& c, const json& p, const std::string& path, const Study& study)
{
    const json* block = c.field(p, path, "block", Kind::object, "the training block object");
    if (!block) {
        return;
    }
#ifdef CLICKER_HAS_BLOCK_CHECK
    for (auto& e : session::check_block(*block, path + "/block", study.resources)) {
        c.fail(std::move(e.path), std::move(e.message));
    }
#else
    (void)study;
#endif
}

} // namespace

void check_phase(const ResolvedPhase& phase, const Study& study, Checker& c, std::set<std::string>& files)
{
    const json& p = phase.params;
    const std::string& path = phase.source_path;
    const std::string& t = phase.type;
    if (t == "consent") {
        c.field(p, path, "version", Kind::string, "the consent text's version, stored with the answer");
        text_file(c, p, path, "text", true, files);
        c.field(p, path, "agree_label", Kind::string, "the agree button's label");
        c.field(p, path, "decline_label", Kind::string, "the decline button's label");
        c.field(p, path, "title", Kind::string, "the page title", false);
    } else if (t == "instructions") {
        const json* pages = c.field(p, path, "pages", Kind::array, "a non-empty list of text files");
        if (pages) {
            if (pages->empty()) {
                c.fail(path + "/pages", "expected a non-empty list of text files");
            }
            for (std::size_t i = 0; i < pages->size(); ++i) {
                if (!(*pages)[i].is_string()) {
                    c.fail(path + "/pages/" + std::to_string(i), "expected a text file in the study folder");
                } else {
                    files.insert((*pages)[i].get<std::string>());
                }
            }
        }
        c.field(p, path, "title", Kind::string, "the page title");
    } else if (t == "survey") {
        check_survey(c, p, path, study, files);
    } else if (t == "prompt") {
        c.field(p, path, "question", Kind::string, "the question participants see");
        c.field(p, path, "required", Kind::boolean, "true or false", false);
        c.field(p, path, "title", Kind::string, "the page title");
        if (const json* m = c.field(p, path, "max_length", Kind::integer, "a length from 1 to 20000", false)) {
            if (m->get<std::int64_t>() < 1 || m->get<std::int64_t>() > 20000) {
                c.fail(path + "/max_length", "expected a length from 1 to 20000");
            }
        }
    } else if (t == "colour_vision") {
        check_colour_vision(c, p, path);
        c.field(p, path, "title", Kind::string, "the page title");
        text_file(c, p, path, "intro", false, files);
    } else if (t == "completion") {
        c.field(p, path, "title", Kind::string, "the page title");
    } else if (t == "practice_control" || t == "practice_feedback") {
        practice::check_practice_phase(t, p, path, c, files); // the server holds the game: no learner block
    } else if (is_training_phase_type(t)) {
        check_block(c, p, path, study);
        if (t == "verification") {
            if (const json* a = c.field(p, path, "attempts", Kind::integer, "a number of attempts from 2 to 10")) {
                if (a->get<std::int64_t>() < 2 || a->get<std::int64_t>() > 10) {
                    c.fail(path + "/attempts", "expected a number of attempts from 2 to 10 (at least 2: Prolific's guidance)");
                }
            }
        }
    }
}

} // namespace clicker::study
