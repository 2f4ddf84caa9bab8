#include "server/export/survey_items.hpp"

#include "server/export/query_rows.hpp"

#include <SQLiteCpp/Database.h>
#include <SQLiteCpp/Statement.h>

#include <algorithm>
#include <set>
#include <sstream>

namespace clicker::exporting {

const char* responses_from_sql()
{
    return " FROM survey_responses s JOIN participants p ON p.participant_id = s.participant_id "
           " LEFT JOIN (SELECT participant_id, phase_index, phase_id, MAX(attempt) FROM phase_results "
           "            GROUP BY participant_id, phase_index) r "
           "   ON r.participant_id = s.participant_id AND r.phase_index = s.phase_index ";
}

std::vector<SurveyItemColumn> survey_item_columns(SQLite::Database& db, const ExportOptions& options)
{
    std::vector<SurveyItemColumn> items;
    if (!has_tables(db, {"participants", "phase_results", "survey_responses"})) {
        return items;
    }
    SQLite::Statement q(db, std::string("SELECT COALESCE(r.phase_id, 'phase' || s.phase_index), s.item_id, "
                                        "MIN(s.phase_index), GROUP_CONCAT(DISTINCT json_type(s.value)), "
                                        "GROUP_CONCAT(DISTINCT s.item_type), MIN(s.wording)") +
                                responses_from_sql() +
                                "WHERE " + participant_match(db, options, "p") + " GROUP BY 1, 2 ORDER BY 3, 2");
    bind_study(q, options);
    static const std::set<std::string> numbers{"integer", "real"};
    while (q.executeStep()) {
        SurveyItemColumn c;
        c.phase_id = q.getColumn(0).getString();
        c.item_id = q.getColumn(1).getString();
        std::set<std::string> types;
        std::stringstream list(q.getColumn(3).getString());
        for (std::string t; std::getline(list, t, ',');) {
            types.insert(t);
        }
        ColumnType type = ColumnType::text;
        if (!types.empty() && types == std::set<std::string>{"integer"}) {
            type = ColumnType::integer;
        } else if (!types.empty() && std::includes(numbers.begin(), numbers.end(), types.begin(), types.end())) {
            type = ColumnType::real;
        }
        const std::string item_type = q.getColumn(4).getString();
        c.spec = ColumnSpec{c.phase_id + "." + c.item_id, type, "",
                            "the answers of a " + item_type + " item; lists as compact JSON; empty when skipped",
                            "The answer to survey item " + c.item_id + " of phase " + c.phase_id + " (shown as: " +
                                q.getColumn(5).getString() + ")."};
        items.push_back(std::move(c));
    }
    return items;
}

} // namespace clicker::exporting
