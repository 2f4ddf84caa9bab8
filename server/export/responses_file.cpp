// responses.csv: every survey answer in long form, with the wording shown
// and the times of its page.
#include "server/export/files.hpp"
#include "server/export/query_rows.hpp"
#include "server/export/survey_items.hpp"

#include <SQLiteCpp/Database.h>
#include <SQLiteCpp/Statement.h>

namespace clicker::exporting {

namespace {

using T = ColumnType;

std::vector<ColumnSpec> response_columns()
{
    return {
        {"participant_id", T::text, "", "UUID", "The participant."},
        {"study", T::text, "", "a study name", "The study."},
        {"condition", T::text, "", "a cell label or empty", "The participant's between-subjects condition."},
        {"phase_index", T::integer, "", ">= 0", "The survey's position in the participant's flow."},
        {"phase_id", T::text, "", "a phase id", "The survey phase's id."},
        {"item_id", T::text, "", "an item id of the survey", "The item."},
        {"item_type", T::text, "", "single, multi, likert, number, text, ...", "The item's type."},
        {"value", T::text, "", "text; lists and objects as compact JSON; empty when skipped",
         "The answer: a text or option value as itself, a number in decimal, a list as JSON."},
        {"value_number", T::real, "", "empty unless numeric", "The answer when it is a number (Likert, number items)."},
        {"other_text", T::text, "", "text or empty", "The free text of an 'other' option."},
        {"wording", T::text, "", "text", "The item's label as shown (the wording version)."},
        {"attention_check", T::boolean, "", "0, 1", "Whether the item is an attention check."},
        {"attention_pass", T::boolean, "", "0, 1, empty", "Whether an attention check was passed."},
        {"submitted_us", T::integer, "us since the Unix epoch", "", "When the page was submitted."},
        {"time_on_page_ms", T::integer, "ms", ">= 0 or empty", "The page's reported time on page."},
    };
}

std::size_t write_responses(SQLite::Database& db, const ExportOptions& options, const std::vector<ColumnSpec>& columns,
                            CsvWriter& csv, const Progress& progress)
{
    if (!has_tables(db, {"participants", "phase_results", "survey_responses"})) {
        return 0;
    }
    const std::string where = "WHERE " + participant_match(db, options, "p") + " ";
    SQLite::Statement total(db, std::string("SELECT COUNT(*)") + responses_from_sql() + where);
    bind_study(total, options);
    ProgressCounter counter(progress, "responses.csv", count_of(total));
    SQLite::Statement rows(
        db, std::string("SELECT s.participant_id, p.study, p.cell_label, s.phase_index, "
                        "COALESCE(r.phase_id, 'phase' || s.phase_index), s.item_id, s.item_type, "
                        "CASE json_type(s.value) WHEN 'text' THEN json_extract(s.value, '$') ELSE s.value END, "
                        "CASE WHEN json_type(s.value) IN ('integer', 'real') THEN json_extract(s.value, '$') END, "
                        "s.other_text, s.wording, s.attention_check, s.attention_pass, "
                        "(SELECT MAX(submitted_us) FROM phase_results x WHERE x.participant_id = s.participant_id "
                        "   AND x.phase_index = s.phase_index), "
                        "(SELECT time_on_page_ms FROM phase_results x WHERE x.participant_id = s.participant_id "
                        "   AND x.phase_index = s.phase_index ORDER BY attempt DESC LIMIT 1)") +
                responses_from_sql() + where + "ORDER BY s.participant_id, s.phase_index, s.item_id");
    bind_study(rows, options);
    write_query_rows(rows, columns, "responses.csv", csv, counter);
    return counter.finish();
}

} // namespace

ExportFile responses_file()
{
    return ExportFile{"responses.csv", "Every survey answer in long form, with the wording shown and the page times.",
                      [](SQLite::Database&, const ExportOptions&) { return response_columns(); }, write_responses};
}

} // namespace clicker::exporting
