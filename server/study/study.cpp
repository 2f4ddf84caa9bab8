#include "server/study/study.hpp"

#include "server/study/checker.hpp"
#include "server/study/flow_resolver.hpp"
#include "server/study/phase_kind.hpp"
#include "server/study/rich_text.hpp"

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>

namespace clicker::study {

namespace {

using nlohmann::json;

constexpr int supported_format = 2;

std::optional<std::string> read_file(const std::filesystem::path& file)
{
    std::ifstream in(file, std::ios::binary);
    if (!in) {
        return std::nullopt;
    }
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

bool valid_name(const std::string& s)
{
    return !s.empty() && s.size() <= 64 && s.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789-_") == std::string::npos;
}

// A path inside the study folder: relative, no "..", no absolute parts.
bool safe_relative(const std::string& file)
{
    const std::filesystem::path p(file);
    if (file.empty() || p.is_absolute()) {
        return false;
    }
    for (const auto& part : p) {
        if (part == "..") {
            return false;
        }
    }
    return true;
}

std::vector<Level> load_levels(Checker& c, const json& list, const std::string& path)
{
    std::vector<Level> out;
    std::set<std::string> ids;
    if (list.empty()) {
        c.fail(path, "expected a non-empty list");
    }
    for (std::size_t i = 0; i < list.size(); ++i) {
        const std::string here = path + "/" + std::to_string(i);
        const json& l = list[i];
        if (!l.is_object()) {
            c.fail(here, "expected {\"id\", \"values\"}");
            continue;
        }
        Level level;
        if (const json* id = c.field(l, here, "id", Kind::string, "an id")) {
            level.id = id->get<std::string>();
            if (!ids.insert(level.id).second) {
                c.fail(here + "/id", "duplicate id '" + level.id + "'");
            }
        }
        if (const json* v = c.field(l, here, "values", Kind::object, "an object of values", false)) {
            level.values = *v;
        }
        out.push_back(std::move(level));
    }
    return out;
}

void load_design(Checker& c, const json& doc, Study& study)
{
    const json* design = c.field(doc, "", "design", Kind::object, "the design object", false);
    if (!design) {
        return;
    }
    const std::string mode = c.string_or(*design, "/design", "assignment", "\"balanced\" or \"random\"", "balanced");
    if (mode != "balanced" && mode != "random") {
        c.fail("/design/assignment", "expected \"balanced\" or \"random\"");
    }
    study.design.balanced = mode == "balanced";
    std::set<std::string> names{"condition"};
    if (const json* between = c.field(*design, "/design", "between", Kind::array, "a list of factors", false)) {
        for (std::size_t i = 0; i < between->size(); ++i) {
            const std::string here = "/design/between/" + std::to_string(i);
            const json& f = (*between)[i];
            if (!f.is_object()) {
                c.fail(here, "expected a factor {\"name\", \"levels\"}");
                continue;
            }
            BetweenFactor factor;
            if (const json* n = c.field(f, here, "name", Kind::string, "the factor's name")) {
                factor.name = n->get<std::string>();
                if (!names.insert(factor.name).second) {
                    c.fail(here + "/name", "the name '" + factor.name + "' is already used");
                }
            }
            if (const json* levels = c.field(f, here, "levels", Kind::array, "a list of levels")) {
                factor.levels = load_levels(c, *levels, here + "/levels");
            }
            study.design.between.push_back(std::move(factor));
        }
    }
    if (const json* within = c.field(*design, "/design", "within", Kind::array, "a list of sequences", false)) {
        for (std::size_t i = 0; i < within->size(); ++i) {
            const std::string here = "/design/within/" + std::to_string(i);
            const json& w = (*within)[i];
            if (!w.is_object()) {
                c.fail(here, "expected a sequence {\"name\", \"items\", \"order\"}");
                continue;
            }
            WithinSequence seq;
            if (const json* n = c.field(w, here, "name", Kind::string, "the sequence's name")) {
                seq.name = n->get<std::string>();
                if (!names.insert(seq.name).second) {
                    c.fail(here + "/name", "the name '" + seq.name + "' is already used");
                }
            }
            if (const json* items = c.field(w, here, "items", Kind::array, "a list of items")) {
                seq.items = load_levels(c, *items, here + "/items");
            }
            const std::string order = c.string_or(w, here, "order",
                                                  "fixed, permutation, latin_square, balanced_latin_square or random", "fixed");
            static const std::map<std::string, OrderDesign> orders{
                {"fixed", OrderDesign::fixed},
                {"permutation", OrderDesign::permutation},
                {"latin_square", OrderDesign::latin_square},
                {"balanced_latin_square", OrderDesign::balanced_latin_square},
                {"random", OrderDesign::random}};
            if (const auto it = orders.find(order); it != orders.end()) {
                seq.order = it->second;
            } else {
                c.fail(here + "/order", "expected fixed, permutation, latin_square, balanced_latin_square or random");
            }
            if (seq.order == OrderDesign::permutation && seq.items.size() > 6) {
                c.fail(here + "/order", "a full permutation of more than 6 items has too many cells; use a Latin square");
            }
            study.design.within.push_back(std::move(seq));
        }
    }
}

void load_recruitment(Checker& c, const json& doc, Study& study)
{
    const json* r = c.field(doc, "", "recruitment", Kind::object, "the recruitment object");
    if (!r) {
        return;
    }
    auto flag = [&](const char* key, bool fallback) {
        const json* v = c.field(*r, "/recruitment", key, Kind::boolean, "true or false", false);
        return v ? v->get<bool>() : fallback;
    };
    study.recruitment.prolific = flag("prolific", true);
    study.recruitment.direct = flag("direct", false);
    study.recruitment.mturk = flag("mturk", false);
    if (const json* panel = c.field(*r, "/recruitment", "panel", Kind::object, "the panel adapter object", false)) {
        PanelAdapter a;
        a.id_param = c.string_or(*panel, "/recruitment/panel", "id_param", "the query parameter with the panel's id", "", true);
        a.session_param = c.string_or(*panel, "/recruitment/panel", "session_param", "a query parameter name", "");
        a.redirect = c.string_or(*panel, "/recruitment/panel", "redirect", "a URL template with {code}", "", true);
        if (!a.redirect.empty() && a.redirect.rfind("https://", 0) != 0) {
            c.fail("/recruitment/panel/redirect", "expected an https:// URL template with {code}");
        }
        study.recruitment.panel = a;
    }
    if (!study.recruitment.prolific && !study.recruitment.direct && !study.recruitment.mturk && !study.recruitment.panel) {
        c.fail("/recruitment", "enable at least one of prolific, panel, direct, mturk");
    }
}

void load_outcomes(Checker& c, const json& doc, Study& study, std::set<std::string>& files)
{
    const json* o = c.field(doc, "", "outcomes", Kind::object, "the outcomes object");
    if (!o) {
        return;
    }
    for (const auto& [name, value] : o->items()) {
        const std::string here = "/outcomes/" + name;
        static const std::set<std::string> known{"completed",    "screened_out",      "excluded",  "declined",
                                                 "already_done", "started_elsewhere", "abandoned", "requirements_not_met"};
        if (!known.count(name)) {
            c.fail(here, "unknown outcome; expected completed, screened_out, excluded, declined, already_done, "
                         "started_elsewhere, abandoned, requirements_not_met");
            continue;
        }
        if (!value.is_object()) {
            c.fail(here, "expected {\"page\", \"code\"}");
            continue;
        }
        Outcome out;
        out.code = c.string_or(value, here, "code", "the panel's completion code", "");
        if (const json* page = c.field(value, here, "page", Kind::string, "a text file in the study folder")) {
            out.page = page->get<std::string>();
            files.insert(out.page);
        }
        study.outcomes[name] = out;
    }
    for (const char* must : {"completed", "declined", "already_done"}) {
        if (!study.outcomes.count(must)) {
            c.fail(std::string("/outcomes/") + must, "missing; expected {\"page\", \"code\"}");
        }
    }
    // A panel id names a participant but is no credential: someone with it but
    // another submission is shown this page (docs/PARTICIPANT_API.md).
    const bool panel_ids = study.recruitment.prolific || study.recruitment.mturk || study.recruitment.panel.has_value();
    if (panel_ids && !study.outcomes.count("started_elsewhere")) {
        c.fail("/outcomes/started_elsewhere", "missing; a study recruiting with panel ids needs the page shown when "
                                              "their id already started in another browser ({\"page\"})");
    }
    if (study.recruitment.prolific && study.outcomes.count("completed") && study.outcomes["completed"].code.empty()) {
        c.fail("/outcomes/completed/code", "missing; Prolific needs a completion code");
    }
}

void load_bonuses(Checker& c, const json& doc, Study& study)
{
    const json* list = c.field(doc, "", "bonuses", Kind::array, "a list of bonus rules", false);
    if (!list) {
        return;
    }
    for (std::size_t i = 0; i < list->size(); ++i) {
        const std::string here = "/bonuses/" + std::to_string(i);
        const json& b = (*list)[i];
        if (!b.is_object()) {
            c.fail(here, "expected a bonus rule object");
            continue;
        }
        BonusRule rule;
        rule.id = c.string_or(b, here, "id", "an id", "", true);
        rule.phase_type = c.string_or(b, here, "phase_type", "a training phase type", "training");
        rule.metric = c.string_or(b, here, "metric", "a key of the training summary", "", true);
        rule.aggregate = c.string_or(b, here, "aggregate", "max, min, mean or last", "max");
        rule.op = c.string_or(b, here, "op", "one of >, >=, <, <=", ">");
        rule.amount = c.string_or(b, here, "amount", "a decimal amount such as \"1.00\"", "", true);
        rule.currency = c.string_or(b, here, "currency", "a currency code", "GBP");
        rule.reason = c.string_or(b, here, "reason", "the reason participants see", "", true);
        if (const json* t = c.field(b, here, "threshold", Kind::number, "a number")) {
            rule.threshold = t->get<double>();
        }
        if (!std::set<std::string>{"max", "min", "mean", "last"}.count(rule.aggregate)) {
            c.fail(here + "/aggregate", "expected max, min, mean or last");
        }
        if (!std::set<std::string>{">", ">=", "<", "<="}.count(rule.op)) {
            c.fail(here + "/op", "expected one of >, >=, <, <=");
        }
        if (!study.phase_kinds->runs_block(rule.phase_type)) {
            c.fail(here + "/phase_type", "expected a phase type that runs an agent");
        }
        study.bonuses.push_back(std::move(rule));
    }
}

// Structure only: known types, sequences naming a within sequence, nesting.
void check_structure(Checker& c, const json& phases, const std::string& path, const Study& study, int depth)
{
    for (std::size_t i = 0; i < phases.size(); ++i) {
        const std::string here = path + "/" + std::to_string(i);
        const json& p = phases[i];
        if (!p.is_object()) {
            c.fail(here, "expected a phase object with a \"type\"");
            continue;
        }
        const json* type = c.field(p, here, "type", Kind::string, "a phase type");
        c.field(p, here, "id", Kind::string, "the phase's id (stored with its results)", false);
        if (!type) {
            continue;
        }
        const std::string t = type->get<std::string>();
        if (t == "sequence") {
            if (depth >= 3) {
                c.fail(here, "sequences nest at most 3 deep");
                continue;
            }
            c.field(p, here, "over", Kind::string, "the name of a sequence in /design/within");
            if (const json* inner = c.field(p, here, "phases", Kind::array, "a non-empty list of phases")) {
                check_structure(c, *inner, here + "/phases", study, depth + 1);
            }
        } else if (!study.phase_kinds->find(t)) {
            std::string known;
            for (const auto& k : study.phase_kinds->types()) {
                known += k + ", ";
            }
            c.fail(here + "/type", "unknown phase type '" + t + "'; expected " + known + "or sequence");
        }
    }
}

// Resolves the flow of every cell (two seeds, so random orders differ) and
// checks each resolved phase with its kind: a reference valid in one
// condition only is caught. Errors are reported once per path and message.
void check_flows(Checker& c, Study& study, std::set<std::string>& files)
{
    study.cells = enumerate_cells(study.design);
    std::set<std::pair<std::string, std::string>> seen;
    auto add_unique = [&](std::vector<StudyError>& found) {
        for (auto& e : found) {
            if (seen.insert({e.path, e.message}).second) {
                c.fail(std::move(e.path), std::move(e.message));
            }
        }
    };
    {
        std::vector<StudyError> first;
        (void)resolve_first_phase(study, 0, first);
        for (auto& e : first) {
            e.message += " (the consent comes before assignment and cannot use conditions)";
        }
        add_unique(first);
    }
    std::set<std::pair<std::string, std::string>> needed_outcomes; // (outcome, phase type) the flows' kinds need
    for (std::size_t cell = 0; cell < study.cells.size(); ++cell) {
        for (const std::uint64_t seed : {0ULL, 1ULL}) {
            std::vector<StudyError> found;
            const ResolvedFlow flow = resolve_flow(study, study.cells[cell], seed, found);
            Checker phase_checker;
            for (const auto& phase : flow.phases) {
                const PhaseKind* kind = study.phase_kinds->find(phase.type);
                if (!kind) {
                    continue; // reported by the structure check
                }
                kind->check(phase, study, phase_checker, files);
                for (const auto& outcome : kind->required_outcomes()) {
                    needed_outcomes.insert({outcome, phase.type});
                }
            }
            if (flow.phases.empty() || flow.phases.back().type != "completion") {
                found.push_back({"/phases", "the flow must end with a completion phase"});
            }
            for (std::size_t i = 0; i + 1 < flow.phases.size(); ++i) {
                if (flow.phases[i].type == "completion") {
                    found.push_back({flow.phases[i].source_path, "only the last phase may be the completion"});
                }
            }
            add_unique(found);
            add_unique(phase_checker.errors);
            c.merge_keys(phase_checker);
        }
    }
    for (const auto& [outcome, type] : needed_outcomes) {
        if (!study.outcomes.count(outcome)) {
            c.fail("/outcomes/" + outcome, "missing; a " + type + " phase needs the " + outcome + " outcome");
        }
    }
}

// Reads every text file the study names into study.texts.
void read_texts(Checker& c, Study& study, const std::set<std::string>& files)
{
    for (const auto& file : files) {
        if (!safe_relative(file)) {
            c.fail("/", "the text file '" + file + "' must be a relative path inside the study folder");
            continue;
        }
        const auto content = read_file(study.folder / file);
        if (!content) {
            c.fail("/", "cannot read the text file '" + file + "' in " + study.folder.string());
            continue;
        }
        if (!is_valid_utf8(*content)) {
            c.fail("/", "the text file '" + file + "' is not UTF-8 text; save it as UTF-8");
            continue;
        }
        study.texts[file] = *content;
    }
}

} // namespace

nlohmann::json rendered_text(const Study& study, const std::string& file)
{
    const auto it = study.texts.find(file);
    return file.empty() || it == study.texts.end() ? json::array() : parse_rich_text(it->second);
}

const std::vector<std::string>& required_string_keys()
{
    static const std::vector<std::string> keys{
        "continue", "required", "choose_one", "number_range", "too_long", "saving", "save_failed", "retry",
        "loading", "code_label", "redirect_notice", "mturk_submit", "other_text_label", "errors_heading",
        "training_unavailable", "preview_notice"};
    return keys;
}

const std::vector<std::string>& optional_string_keys()
{
    // web/js/flow/strings.js has a generic fall-back for each (a test compares the two).
    static const std::vector<std::string> keys{"back",         "next",           "optional",
                                               "link_refused", "no_participant", "plate_of",
                                               "exclusive_choice", "not_asked", "copy_code",
                                               "code_copied",  "swatch_name"};
    return keys;
}

StudyLoad load_study(const std::filesystem::path& folder, const PhaseCatalog& phase_kinds)
{
    Checker c;
    const auto text = read_file(folder / "study.json");
    if (!text) {
        StudyLoad failed;
        failed.errors.push_back({"", "cannot read " + (folder / "study.json").string()});
        return failed;
    }
    const json doc = json::parse(*text, nullptr, false);
    if (doc.is_discarded() || !doc.is_object()) {
        StudyLoad failed;
        failed.errors.push_back({"", (folder / "study.json").string() + " is not a JSON object"});
        return failed;
    }
    Study study;
    study.phase_kinds = &phase_kinds;
    study.folder = folder;
    study.resources.folder = folder;
    c.known(doc, "", {"$schema"}); // docs/study.schema.json, for editors
    if (const json* format = c.field(doc, "", "format", Kind::integer, "the format number 2")) {
        if (format->get<std::int64_t>() != supported_format) {
            c.fail("/format", "this clicker reads study format 2");
        }
    }
    if (const json* name = c.field(doc, "", "name", Kind::string, "a name of lower-case letters, digits, '-' and '_'")) {
        study.name = name->get<std::string>();
        if (!valid_name(study.name)) {
            c.fail("/name", "expected 1 to 64 lower-case letters, digits, '-' and '_'");
        }
    }
    study.title = c.string_or(doc, "", "title", "the title participants see", "", true);
    if (const json* t = c.field(doc, "", "timeout_minutes", Kind::integer, "minutes of inactivity before a participant is abandoned (5 to 1440)")) {
        study.timeout_minutes = static_cast<int>(t->get<std::int64_t>());
        if (study.timeout_minutes < 5 || study.timeout_minutes > 1440) {
            c.fail("/timeout_minutes", "expected minutes from 5 to 1440");
        }
    }
    // Optional while drafting; clicker check --launch requires it.
    if (const json* e = c.field(doc, "", "estimated_minutes", Kind::integer,
                                "the expected duration in minutes (1 to 1440)", false)) {
        study.estimated_minutes = static_cast<int>(e->get<std::int64_t>());
        if (study.estimated_minutes < 1 || study.estimated_minutes > 1440) {
            c.fail("/estimated_minutes", "expected minutes from 1 to 1440");
        }
    }
    if (const json* file = c.field(doc, "", "environments", Kind::string, "a file name in the study folder", false)) {
        try {
            study.resources.environments = learner::cleanup::load_environments(folder / file->get<std::string>());
        } catch (const std::exception& e) {
            c.fail("/environments", e.what());
        }
    }
    if (const json* res = c.field(doc, "", "resources", Kind::object, "an object of name: JSON file", false)) {
        for (const auto& [name, file] : res->items()) {
            const std::string here = "/resources/" + name;
            if (!file.is_string() || !safe_relative(file.get<std::string>())) {
                c.fail(here, "expected a JSON file in the study folder");
                continue;
            }
            const auto content = read_file(folder / file.get<std::string>());
            const json parsed = content ? json::parse(*content, nullptr, false) : json();
            if (!content || parsed.is_discarded()) {
                c.fail(here, "cannot read " + file.get<std::string>() + " as JSON");
                continue;
            }
            study.resources.data_files[name] = parsed;
        }
    }
    if (const json* strings = c.field(doc, "", "strings", Kind::object, "the shell's wording")) {
        for (const auto& key : required_string_keys()) {
            c.field(*strings, "/strings", key, Kind::string, "text participants see");
        }
        for (const auto& key : optional_string_keys()) {
            c.field(*strings, "/strings", key, Kind::string, "text participants see", false);
        }
        study.strings = *strings;
    }
    if (const json* scales = c.field(doc, "", "scales", Kind::object, "named Likert scales", false)) {
        for (const auto& [name, points] : scales->items()) {
            bool ok = points.is_array() && points.size() >= 2 && points.size() <= 11;
            for (const auto& p : points) {
                ok = ok && p.is_string();
            }
            if (!ok) {
                c.fail("/scales/" + name, "expected a list of 2 to 11 point labels");
            }
        }
        study.scales = *scales;
    }
    std::set<std::string> files;
    load_recruitment(c, doc, study);
    load_outcomes(c, doc, study, files);
    study.requirements = load_requirements(c, doc);
    if (study.requirements && !study.outcomes.count("requirements_not_met")) {
        c.fail("/outcomes/requirements_not_met",
               "missing; a study with requirements needs its page and code ({\"page\", \"code\"})");
    }
    load_design(c, doc, study);
    load_bonuses(c, doc, study);
    if (const json* phases = c.field(doc, "", "phases", Kind::array, "a non-empty list of phases")) {
        study.phases = *phases;
        check_structure(c, *phases, "/phases", study, 0);
        if (phases->empty()) {
            c.fail("/phases", "expected a non-empty list of phases");
        } else if (!(*phases)[0].is_object() || (*phases)[0].value("type", "") != "consent") {
            c.fail("/phases/0/type", "the first phase must be the consent (nothing is stored before it)");
        }
    }
    // Every error in one run: the phases are resolved and checked unless the
    // design or the phases' own structure is broken (a flow cannot be
    // resolved then); typos, missing fields and texts are all reported.
    const bool resolvable = std::none_of(c.errors.begin(), c.errors.end(), [](const StudyError& e) {
        return e.path.rfind("/design", 0) == 0 || e.path.rfind("/phases", 0) == 0;
    });
    if (resolvable) {
        check_flows(c, study, files);
    }
    read_texts(c, study, files);
    for (auto& e : c.unknown_keys()) {
        // Unresolved phases were looked into for their structure only.
        if (resolvable || e.path.rfind("/phases", 0) != 0) {
            c.fail(std::move(e.path), std::move(e.message));
        }
    }
    StudyLoad out;
    if (!c.errors.empty()) {
        out.errors = std::move(c.errors);
        out.draft = std::move(study);
        return out;
    }
    out.study = std::move(study);
    return out;
}

} // namespace clicker::study
