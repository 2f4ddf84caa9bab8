// events.csv: what happened to a participant over time: flow events (start,
// assignment, phase transitions, resumes, abandonment, finish) and training
// pauses (the page hidden or blurred, or the connection lost and resumed).
#include "server/export/files.hpp"
#include "server/export/query_rows.hpp"

#include <SQLiteCpp/Database.h>
#include <SQLiteCpp/Statement.h>

namespace clicker::exporting {

namespace {

using T = ColumnType;

std::vector<ColumnSpec> event_columns()
{
    return {
        {"participant_id", T::text, "", "UUID", "The participant."},
        {"study", T::text, "", "a study name", "The study."},
        {"at_us", T::integer, "us since the Unix epoch", "", "When the event happened (a pause: when it began)."},
        {"source", T::text, "", "flow, training", "flow: the study flow; training: a training block."},
        {"event", T::text, "",
         "started, resumed, start_refused, assigned, phase, abandoned, finished (flow); pause_hidden, "
         "pause_blur, pause_focus, pause_confirm, pause_disconnected, pause_saving (training)",
         "What happened. start_refused: someone opened the study with this participant's panel id but another "
         "submission, and was shown the started_elsewhere page. pause_focus: keyboard focus left the training "
         "page; pause_confirm: the Finish confirmation was open. pause_disconnected is a lost connection the page "
         "came back from (a reconnect); pause_saving the block waiting for the database."},
        {"phase_index", T::integer, "", ">= 0 or empty", "The flow position the event belongs to."},
        {"session_id", T::text, "", "UUID or empty", "The training session of a pause."},
        {"step_index", T::integer, "", ">= 0 or empty", "The step whose window was open during a pause."},
        {"duration_us", T::integer, "us", ">= 0 or empty", "How long a pause lasted."},
        {"detail", T::text, "", "compact JSON or empty", "The flow event's details (outcome, status, cell, ...)."},
    };
}

std::string events_sql(const std::string& match)
{
    return "SELECT * FROM ("
           " SELECT e.participant_id, p.study, e.at_us, 'flow', e.event, e.phase_index, NULL, NULL, NULL, e.detail "
           " FROM flow_events e JOIN participants p ON p.participant_id = e.participant_id "
           " WHERE " + match + " "
           " UNION ALL "
           " SELECT t.participant_id, p.study, x.started_us, 'training', 'pause_' || x.reason, t.phase_index, "
           "        x.session_id, x.step_index, x.duration_us, NULL "
           " FROM training_pauses x JOIN training_sessions t ON t.session_id = x.session_id "
           " JOIN participants p ON p.participant_id = t.participant_id "
           " WHERE " + match + ") "
           "ORDER BY 1, 3, 4";
}

std::size_t write_events(SQLite::Database& db, const ExportOptions& options, const std::vector<ColumnSpec>& columns,
                         CsvWriter& csv, const Progress& progress)
{
    if (!has_tables(db, {"participants", "flow_events", "training_sessions", "training_pauses"})) {
        return 0;
    }
    const std::string sql = events_sql(participant_match(db, options, "p"));
    SQLite::Statement total(db, "SELECT COUNT(*) FROM (" + sql + ")");
    bind_study(total, options);
    ProgressCounter counter(progress, "events.csv", count_of(total));
    SQLite::Statement rows(db, sql);
    bind_study(rows, options);
    write_query_rows(rows, columns, "events.csv", csv, counter);
    return counter.finish();
}

} // namespace

ExportFile events_file()
{
    return ExportFile{"events.csv", "Phase transitions, pauses and reconnects, in time order per participant.",
                      [](SQLite::Database&, const ExportOptions&) { return event_columns(); }, write_events};
}

} // namespace clicker::exporting
