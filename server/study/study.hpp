#pragma once
// A study as Clicker runs it, loaded from studies/<name>/study.json (format 2).
// docs/STUDY_FORMAT.md describes the file; `clicker check` prints what
// load_study finds wrong.

#include "server/study/design.hpp"
#include "server/study/requirements.hpp"
#include "server/study/study_error.hpp"
#include "server/study/study_resources.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace clicker::study {

class PhaseCatalog;

// How the study ends for a participant: "completed", "screened_out",
// "excluded", "declined", "requirements_not_met", plus the "already_done"
// and "abandoned" pages.
struct Outcome {
    std::string code;  // the panel's completion code; empty: none (ask to return the submission)
    std::string page;  // rich-text file in the study folder shown on the completion page
};

// A generic panel (CloudResearch Connect, SONA, ...): which query parameters
// carry the ids, and where to send the participant at the end.
struct PanelAdapter {
    std::string id_param;                 // e.g. "participantId"
    std::string session_param;            // optional, e.g. "assignmentId"
    std::string redirect;                 // template with {code}, {id}, {session}
};

struct Recruitment {
    bool prolific = true;
    bool direct = true;                   // pilots and lab use: no external id
    std::optional<PanelAdapter> panel;
    bool mturk = false;                   // legacy: MTurk closed to new requesters in 2026
};

// A bonus declared in the study, evaluated on the server at completion over
// the summaries the training phases stored.
struct BonusRule {
    std::string id;
    std::string phase_type = "training"; // which phases' summaries count
    std::string metric;                   // a key of the training summary, e.g. "accuracy"
    std::string aggregate = "max";        // "max", "min", "mean", "last"
    std::string op = ">";                 // ">", ">=", "<", "<="
    double threshold = 0.0;
    std::string amount;                   // decimal string in the study currency, e.g. "1.00"
    std::string currency = "GBP";
    std::string reason;
};

struct Study {
    const PhaseCatalog* phase_kinds = nullptr; // what each phase type is (server/phases/), set by load_study
    int format = 2;
    std::string name;
    std::string title;
    std::filesystem::path folder;
    int timeout_minutes = 90;             // inactive longer: abandoned, slot released
    int estimated_minutes = 0;            // for the summary and the consent text
    Recruitment recruitment;
    std::map<std::string, Outcome> outcomes;
    Design design;
    std::vector<Cell> cells;              // enumerate_cells(design)
    nlohmann::json phases = nlohmann::json::array(); // validated phase definitions (unresolved)
    std::vector<BonusRule> bonuses;
    std::optional<Requirements> requirements; // checked on the consent page, before consent
    nlohmann::json strings = nlohmann::json::object(); // the shell's wording ("strings" in study.json)
    nlohmann::json scales = nlohmann::json::object();  // named Likert scales: name -> [point labels]
    std::map<std::string, std::string> texts;          // every text file the study names, read at load
    StudyResources resources;
};

struct StudyLoad {
    std::optional<Study> study;
    std::vector<StudyError> errors; // empty when study is set
    // With errors: as much of the study as was read (its texts among it),
    // for checks that still make sense (clicker check --launch).
    std::optional<Study> draft;
};

// Never throws: every problem becomes a StudyError. `phase_kinds` (the app
// layer's phases::standard_catalog()) must outlive the study.
[[nodiscard]] StudyLoad load_study(const std::filesystem::path& folder, const PhaseCatalog& phase_kinds);

// A text file of the study (read at load) as rich-text nodes; empty for none.
[[nodiscard]] nlohmann::json rendered_text(const Study& study, const std::string& file);

// The keys "strings" must define (the wording of the participant shell),
// and those it may define (the shell has a generic fall-back for each).
[[nodiscard]] const std::vector<std::string>& required_string_keys();
[[nodiscard]] const std::vector<std::string>& optional_string_keys();

} // namespace clicker::study
