#include "server/export/export_file.hpp"

namespace clicker::exporting {

std::string_view type_name(ColumnType type)
{
    switch (type) {
    case ColumnType::integer: return "integer";
    case ColumnType::real: return "real";
    case ColumnType::text: return "text";
    case ColumnType::boolean: return "boolean";
    }
    return "text";
}

namespace {

using T = ColumnType;

// steps.csv on the schema of migrations/0001: one row per step the server
// sent, with the presses the participant gave while that step was shown.
ExportFile steps_file()
{
    return ExportFile{
        "steps.csv",
        "One row per step the agent took, with the feedback presses given for it.",
        {
            {"session_id", T::text, "", "UUID", "The training session (random UUID; never an external ID)."},
            {"study", T::text, "", "a study folder name", "The study the session belongs to."},
            {"environment", T::text, "", "an environment id of the study", "The environment trained in."},
            {"step_interval_ms", T::integer, "ms", "> 0", "The session's configured time between steps."},
            {"step_index", T::integer, "", ">= 0", "The step's position in its session, from 0."},
            {"action", T::text, "", "an action name of the domain", "The action the agent took."},
            {"state", T::text, "", "compact JSON", "The environment state after the action."},
            {"scheduled_us", T::integer, "us since the Unix epoch", "", "When the step was due (absolute deadline)."},
            {"sent_us", T::integer, "us since the Unix epoch", "", "When the server handed the step to the socket."},
            {"send_lateness_us", T::integer, "us", ">= 0 normally", "sent_us - scheduled_us."},
            {"reward_presses", T::integer, "", ">= 0", "Reward presses the participant gave while seeing this step."},
            {"punish_presses", T::integer, "", ">= 0", "Punish presses the participant gave while seeing this step."},
            {"credited_feedback", T::integer, "", "-1, 0, 1",
             "The feedback credited to the step: the value of its last press (LAMBDAS rule), 0 when none."},
            {"first_press_latency_us", T::integer, "us", ">= 0 or empty",
             "Server receive time of the step's first press minus sent_us; empty when no press."},
        },
        "SELECT t.session_id, s.study, s.environment, s.step_interval_ms, t.step_index, t.action, t.state, "
        "t.scheduled_us, t.sent_us, t.sent_us - t.scheduled_us, "
        "(SELECT COUNT(*) FROM feedback f INDEXED BY feedback_by_step WHERE f.session_id = t.session_id AND f.step_index = t.step_index AND f.value = 1), "
        "(SELECT COUNT(*) FROM feedback f INDEXED BY feedback_by_step WHERE f.session_id = t.session_id AND f.step_index = t.step_index AND f.value = -1), "
        "COALESCE((SELECT f.value FROM feedback f INDEXED BY feedback_by_step WHERE f.session_id = t.session_id AND f.step_index = t.step_index "
        "          ORDER BY f.client_seq DESC LIMIT 1), 0), "
        "(SELECT MIN(f.received_us) FROM feedback f INDEXED BY feedback_by_step WHERE f.session_id = t.session_id AND f.step_index = t.step_index) "
        "  - t.sent_us "
        "FROM steps t JOIN sessions s USING (session_id) "
        "WHERE ?1 IS NULL OR s.study = ?1 "
        "ORDER BY t.session_id, t.step_index",
        {"sessions", "steps", "feedback"}};
}

ExportFile codebook()
{
    return ExportFile{
        "codebook.csv",
        "Every column of every exported file: its meaning, unit, type and allowed values.",
        {
            {"file", T::text, "", "a file name of this export", "The CSV file the column is in."},
            {"column", T::text, "", "", "The column's header."},
            {"type", T::text, "", "integer, real, text, boolean",
             "integer/real: plain decimal numbers; boolean: 0 or 1; text: UTF-8, where a value beginning with "
             "= + - @ tab CR LF or an apostrophe carries one extra leading apostrophe (remove it when reading)."},
            {"unit", T::text, "", "", "The unit of a number; empty when it has none."},
            {"allowed", T::text, "", "", "The values or range the column takes; an empty cell means missing."},
            {"meaning", T::text, "", "", "What the column records."},
        },
        "",
        {}};
}

} // namespace

const std::vector<ExportFile>& export_files()
{
    static const std::vector<ExportFile> files{steps_file()};
    return files;
}

const ExportFile& codebook_file()
{
    static const ExportFile file = codebook();
    return file;
}

const ExportFile* find_export_file(std::string_view name)
{
    if (name == codebook_file().name) {
        return &codebook_file();
    }
    for (const auto& f : export_files()) {
        if (f.name == name) {
            return &f;
        }
    }
    return nullptr;
}

} // namespace clicker::exporting
