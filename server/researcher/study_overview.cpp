#include "server/researcher/study_overview.hpp"

#include "server/study/design.hpp"

#include <SQLiteCpp/Database.h>
#include <SQLiteCpp/Statement.h>

#include <map>
#include <string>
#include <vector>

namespace clicker::researcher {

namespace {

const std::vector<std::string>& state_names()
{
    static const std::vector<std::string> names{"started",   "consented",    "in_tutorial", "training", "completed",
                                                "screened_out", "excluded", "declined",    "abandoned"};
    return names;
}

const std::vector<std::string>& funnel_stages()
{
    static const std::vector<std::string> stages{"started", "consented", "passed_screening", "began_training",
                                                 "completed"};
    return stages;
}

struct CellCount {
    std::string label;
    std::int64_t fill = 0;     // completed + active
    std::int64_t assigned = 0; // every participant given the cell
};

struct StudyCounts {
    std::map<std::string, std::int64_t> states;
    std::map<std::string, std::int64_t> funnel;
    std::map<std::int64_t, CellCount> cells;
};

std::string state_of(const std::string& status, bool consented, const std::string& running)
{
    if (status != "started" && status != "active") {
        return status;
    }
    if (running == "training") {
        return "training";
    }
    if (running == "tutorial" || running == "verification" || running == "practice_control" ||
        running == "practice_feedback") {
        return "in_tutorial";
    }
    return consented ? "consented" : "started";
}

nlohmann::json counts_json(const std::vector<std::string>& keys, const std::map<std::string, std::int64_t>& counts)
{
    nlohmann::json out = nlohmann::json::object();
    for (const auto& k : keys) {
        const auto it = counts.find(k);
        out[k] = it == counts.end() ? 0 : it->second;
    }
    return out;
}

} // namespace

nlohmann::json study_overviews(SQLite::Database& db, const study::Study& served)
{
    std::map<std::string, StudyCounts> by_study;
    by_study[served.name];
    // The block running now is the open training session of the current
    // phase; without the 0003 tables nobody runs one.
    const bool training_tables = db.tableExists("training_sessions");
    const std::string running =
        training_tables ? "(SELECT t.phase_type FROM training_sessions t WHERE t.participant_id = p.participant_id "
                          "  AND t.phase_index = p.current_phase AND t.ended_us IS NULL ORDER BY t.attempt DESC LIMIT 1)"
                        : "NULL";
    const std::string began = training_tables ? "EXISTS (SELECT 1 FROM training_sessions t WHERE t.participant_id = "
                                                "p.participant_id AND t.phase_type = 'training')"
                                              : "0";
    SQLite::Statement q(db, "SELECT p.study, p.status, "
                            "  EXISTS (SELECT 1 FROM consents c WHERE c.participant_id = p.participant_id AND c.agreed = 1), " +
                                running + ", " + began + ", p.cell, p.cell_label FROM participants p "
                                "WHERE p.preview_cell IS NULL"); // previews count nowhere
    while (q.executeStep()) {
        StudyCounts& s = by_study[q.getColumn(0).getString()];
        const std::string status = q.getColumn(1).getString();
        const bool consented = q.getColumn(2).getInt() != 0;
        const std::string state = state_of(status, consented, q.getColumn(3).isNull() ? "" : q.getColumn(3).getString());
        ++s.states[state];
        ++s.funnel["started"];
        if (consented) {
            ++s.funnel["consented"];
            if (status != "screened_out") {
                ++s.funnel["passed_screening"];
            }
        }
        if (q.getColumn(4).getInt() != 0) {
            ++s.funnel["began_training"];
        }
        if (status == "completed") {
            ++s.funnel["completed"];
        }
        if (!q.getColumn(5).isNull()) {
            CellCount& c = s.cells[q.getColumn(5).getInt64()];
            c.label = q.getColumn(6).isNull() ? "" : q.getColumn(6).getString();
            ++c.assigned;
            if (status == "completed" || status == "active") {
                ++c.fill;
            }
        }
    }
    // Every cell of the served design, so an empty cell shows as empty.
    StudyCounts& mine = by_study[served.name];
    for (std::size_t i = 0; i < served.cells.size(); ++i) {
        mine.cells[static_cast<std::int64_t>(i)].label = study::cell_label(served.design, served.cells[i]);
    }

    nlohmann::json out = nlohmann::json::array();
    for (const auto& [name, s] : by_study) {
        nlohmann::json cells = nlohmann::json::array();
        for (const auto& [index, c] : s.cells) {
            cells.push_back({{"cell", index}, {"label", c.label}, {"fill", c.fill}, {"assigned", c.assigned}});
        }
        nlohmann::json funnel = nlohmann::json::array();
        for (const auto& stage : funnel_stages()) {
            const auto it = s.funnel.find(stage);
            funnel.push_back({{"stage", stage}, {"count", it == s.funnel.end() ? 0 : it->second}});
        }
        out.push_back({{"study", name},
                       {"served", name == served.name},
                       {"title", name == served.name ? served.title : ""},
                       {"states", counts_json(state_names(), s.states)},
                       {"cells", std::move(cells)},
                       {"funnel", std::move(funnel)}});
    }
    return out;
}

} // namespace clicker::researcher
