#pragma once
// The survey items answered in an export, one wide column each in
// participants.csv (named <phase_id>.<item_id>), and the SQL that reads an
// answer as a value (a string answer as its text, a number as a number, a
// list or object as compact JSON).

#include "server/export/export_file.hpp"

#include <string>
#include <vector>

namespace SQLite {
class Database;
}

namespace clicker::exporting {

struct SurveyItemColumn {
    std::string phase_id;
    std::string item_id;
    ColumnSpec spec; // name "<phase_id>.<item_id>"
};

// In the order the items were first answered in the flow, then by item id.
[[nodiscard]] std::vector<SurveyItemColumn> survey_item_columns(SQLite::Database& db, const ExportOptions& options);

// FROM clause fragment: survey_responses s joined with its phase id as
// `phase_id` (the latest attempt's) and the participant p.
[[nodiscard]] const char* responses_from_sql();

} // namespace clicker::exporting
