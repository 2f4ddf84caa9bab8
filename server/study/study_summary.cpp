#include "server/study/study_summary.hpp"

#include "server/study/flow_resolver.hpp"

#include <sstream>

namespace clicker::study {

std::string summarise(const Study& study)
{
    std::ostringstream out;
    out << "study '" << study.name << "': " << study.title << "\n";
    out << "  expected duration: " << study.estimated_minutes << " minutes; inactive participants are abandoned after "
        << study.timeout_minutes << " minutes\n";
    out << "  recruitment:";
    if (study.recruitment.prolific) {
        out << " prolific";
    }
    if (study.recruitment.panel) {
        out << " panel";
    }
    if (study.recruitment.mturk) {
        out << " mturk(legacy)";
    }
    if (study.recruitment.direct) {
        out << " direct";
    }
    out << "\n";
    out << "  outcomes:";
    for (const auto& [name, o] : study.outcomes) {
        out << " " << name << (o.code.empty() ? "" : "=" + o.code);
    }
    out << "\n";
    out << "  design: " << (study.design.balanced ? "balanced" : "random") << " assignment\n";
    for (const auto& f : study.design.between) {
        out << "    between " << f.name << ":";
        for (const auto& l : f.levels) {
            out << " " << l.id;
        }
        out << "\n";
    }
    for (const auto& w : study.design.within) {
        out << "    within " << w.name << " (" << order_design_name(w.order) << "):";
        for (const auto& l : w.items) {
            out << " " << l.id;
        }
        out << "\n";
    }
    out << "  cells: " << study.cells.size() << "\n";
    for (std::size_t i = 0; i < study.cells.size(); ++i) {
        out << "    " << i << ": " << cell_label(study.design, study.cells[i]) << "\n";
    }
    std::vector<StudyError> ignored;
    const auto flow = resolve_flow(study, study.cells.front(), 0, ignored);
    out << "  phases (cell 0, seed 0): " << flow.phases.size() << "\n";
    for (const auto& p : flow.phases) {
        out << "    " << p.index << ". " << p.type << " '" << p.id << "'\n";
    }
    return out.str();
}

std::string format_errors(const std::vector<StudyError>& errors)
{
    std::ostringstream out;
    for (const auto& e : errors) {
        out << "  " << (e.path.empty() ? "/" : e.path) << ": " << e.message << "\n";
    }
    return out.str();
}

} // namespace clicker::study
