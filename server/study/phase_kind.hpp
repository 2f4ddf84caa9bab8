#pragma once
// A phase type of the study format (consent, survey, training, ...) as one
// object: what loading a study checks of it, what the page is shown, how a
// submission is validated and stored, and what a simulated participant
// answers. Each kind lives in its own file in server/phases/; the app layer
// fills a PhaseCatalog with them (phases::standard_catalog()) and hands it to
// load_study, which keeps it in the Study, so the flow engine and the
// simulation find a phase's kind by its type. A new phase type is one file
// there, one line in the catalog and one page module in web/js/flow/.

#include "server/study/checker.hpp"
#include "server/study/flow_resolver.hpp"
#include "learner/core/types.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace SQLite {
class Database;
}

namespace clicker::study {

struct Study;

// How a phase ends.
enum class PhaseEnd {
    page,       // the page submits it (POST /api/phases/<i>)
    agent,      // a training session over the WebSocket ends it
    practice,   // the server's practice game (over HTTP) ends it
    completion, // the last page: the flow ends on it
};

// How a phase ended for the participant: on to the next phase, the same
// phase again, or the end of the study with that outcome page.
// requirements_not_met (the consent page's device check) ends with the status
// screened_out and the study's "requirements_not_met" page and code.
enum class PhaseOutcome { next, retry, declined, screened_out, excluded, requirements_not_met };
[[nodiscard]] std::string_view to_string(PhaseOutcome outcome);
[[nodiscard]] std::optional<PhaseOutcome> parse_phase_outcome(std::string_view text);

// What the view of a phase may need beyond the phase itself.
struct ViewContext {
    const Study& study;
    const std::vector<ResolvedPhase>& flow;                     // the participant's phases
    std::function<nlohmann::json(const std::string&)> outcome; // an outcome page's view ("completed", ...)
};

// A page's submission, checked on the server (the page checks too, for the
// participant's sake; this is the check that counts).
struct Submission {
    bool ok = false;
    nlohmann::json errors = nlohmann::json::array(); // [{"item": id, "message": text}]
    nlohmann::json result = nlohmann::json::object(); // what phase_results stores
    PhaseOutcome outcome = PhaseOutcome::next;
};

// What a simulated participant is like on the pages (clicker simulate).
struct SimulatedReader {
    bool agree = true;             // consents
    bool sees_colours = true;      // reads every plate and names every swatch
    double time_on_page_ms = 0.0;
};

// Rows written in the submission's transaction.
using Rows = std::vector<std::function<void(SQLite::Database&)>>;

class PhaseKind {
public:
    virtual ~PhaseKind() = default;

    [[nodiscard]] virtual PhaseEnd ends() const = 0;
    // The study's outcomes a phase of this kind may end in (loading checks they exist).
    [[nodiscard]] virtual std::vector<std::string> required_outcomes() const { return {}; }

    // Checks a resolved phase (after condition references were substituted);
    // errors name JSON paths in study.json. Adds every text file it names to
    // `text_files` (the loader reads them).
    virtual void check(const ResolvedPhase& phase, const Study& study, Checker& c,
                       std::set<std::string>& text_files) const = 0;

    // GET /api/flow's "phase": `view` arrives with index, type, id, attempt
    // and the raw params; the kind renders texts and removes what the page
    // must not see (answers, attention-check keys).
    virtual void view(const ResolvedPhase& phase, const ViewContext& context, nlohmann::json& view) const;

    // A page's submission (PhaseEnd::page kinds). The flow engine has checked
    // that `body` is an object and adds the fields every page sends.
    [[nodiscard]] virtual Submission validate(const ResolvedPhase& phase, const Study& study,
                                              const nlohmann::json& body) const;
    // The kind's own rows for an accepted submission (consents, survey
    // answers, screenings), beside the phase_results row every phase gets.
    virtual void rows(const ResolvedPhase& phase, const std::string& participant_id, const nlohmann::json& result,
                      std::int64_t now_us, Rows& out) const;

    // The outcome of a block that ended (PhaseEnd::agent and practice kinds):
    // next, or retry / excluded for a verification that failed.
    [[nodiscard]] virtual PhaseOutcome block_outcome(const ResolvedPhase& phase, int attempt, bool passed) const;

    // What a simulated participant submits for this page (PhaseEnd::page),
    // from the phase as the view shows it.
    [[nodiscard]] virtual nlohmann::json simulated_answer(const nlohmann::json& phase_view,
                                                          const SimulatedReader& reader, learner::Rng& rng) const;

protected:
    PhaseKind() = default;
    PhaseKind(const PhaseKind&) = default;
    PhaseKind& operator=(const PhaseKind&) = default;
};

// The phase types a study may use, by name. Filled once, then read-only.
class PhaseCatalog {
public:
    void add(std::string type, std::shared_ptr<const PhaseKind> kind);
    [[nodiscard]] const PhaseKind* find(std::string_view type) const;
    [[nodiscard]] std::vector<std::string> types() const; // in name order
    // Whether a phase of this type runs a block (an agent or the practice game).
    [[nodiscard]] bool runs_block(std::string_view type) const;

private:
    std::map<std::string, std::shared_ptr<const PhaseKind>, std::less<>> kinds_;
};

} // namespace clicker::study
