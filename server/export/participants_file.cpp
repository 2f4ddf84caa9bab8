// participants.csv: one row per participant with the design cell, the
// orders drawn, the outcome, durations, the bonus, and every survey answer
// in wide form (one column per item: <phase_id>.<item_id>).
#include "server/export/cells.hpp"
#include "server/export/files.hpp"
#include "server/export/money.hpp"
#include "server/export/query_rows.hpp"
#include "server/export/survey_items.hpp"

#include <SQLiteCpp/Database.h>
#include <SQLiteCpp/Statement.h>

#include <cstdint>
#include <map>
#include <stdexcept>

namespace clicker::exporting {

namespace {

using T = ColumnType;

const std::vector<std::string>& tables()
{
    static const std::vector<std::string> t{"participants", "consents", "phase_results", "survey_responses",
                                            "bonuses", "training_sessions"};
    return t;
}

std::vector<ColumnSpec> fixed_columns()
{
    return {
        {"participant_id", T::text, "", "UUID", "The participant (random UUID; never an external ID)."},
        {"study", T::text, "", "a study name", "The study."},
        {"source", T::text, "", "prolific, panel, direct, mturk", "How the participant arrived."},
        {"status", T::text, "", "started, active, completed, screened_out, excluded, declined, abandoned",
         "The outcome so far."},
        {"cell", T::integer, "", ">= 0 or empty", "The design cell's index, set at consent; empty before."},
        {"condition", T::text, "", "a cell label or empty", "The design cell's label (the between-subjects condition)."},
        {"orders", T::text, "", "compact JSON list or empty",
         "Every order drawn for the participant's sequences: [{sequence, path, entry, order}, ...]."},
        {"current_phase", T::integer, "", ">= 0", "The flow position the participant is at (or ended at)."},
        {"consent_version", T::text, "", "a consent version or empty", "The consent text version answered."},
        {"consent_agreed", T::boolean, "", "0, 1, empty", "Whether the participant agreed."},
        {"created_us", T::integer, "us since the Unix epoch", "", "When the participant first opened the study."},
        {"assigned_us", T::integer, "us since the Unix epoch", "empty before consent", "When the cell was assigned."},
        {"finished_us", T::integer, "us since the Unix epoch", "empty while unfinished", "When the participation ended."},
        {"last_active_us", T::integer, "us since the Unix epoch", "", "The participant's last request."},
        {"duration_us", T::integer, "us", ">= 0 or empty", "finished_us - created_us."},
        {"time_on_pages_ms", T::integer, "ms", ">= 0 or empty", "The sum of the pages' reported time on page."},
        {"training_blocks", T::integer, "", ">= 0", "Training sessions the participant started (attempts included)."},
        // What the consent page measured (participant_devices); empty for a
        // participant who never answered it.
        {"user_agent", T::text, "", "a browser's User-Agent text or empty", "The browser, as it names itself."},
        {"viewport_width", T::integer, "CSS pixels", ">= 0 or empty", "The browser window's inner width."},
        {"viewport_height", T::integer, "CSS pixels", ">= 0 or empty", "The browser window's inner height."},
        {"device_pixel_ratio", T::real, "device pixels per CSS pixel", "> 0 or empty", "The display's pixel ratio."},
        {"frame_interval_ms", T::real, "ms", "> 0 or empty",
         "The median interval between animation frames over about 1 s on the consent page (1000 / the refresh rate); "
         "empty when no frames were drawn."},
        {"frames_measured", T::integer, "", ">= 0 or empty", "Animation frames the interval was measured over."},
        {"primary_pointer", T::text, "", "fine, coarse, none, empty",
         "The primary pointer (CSS pointer media query): fine is a mouse or trackpad, coarse a finger."},
        {"any_fine_pointer", T::boolean, "", "0, 1, empty", "Whether any mouse or trackpad is present."},
        {"max_touch_points", T::integer, "", ">= 0 or empty", "Touch points the device supports (0: no touch screen)."},
        {"visibility_api", T::boolean, "", "0, 1, empty", "Whether the browser has the Page Visibility API."},
        {"requirements_unmet", T::text, "", "compact JSON list or empty",
         "The study's requirements the device fell short of ([] when all were met; empty when the study states none): "
         "a participant with any ended before consent, screened out, with the requirements_not_met page."},
        {"bonus_cents", T::integer, "cents (1/100 of bonus_currency)", ">= 0 or empty",
         "The bonus earned (sum of the eligible bonus rules); empty when no rule was evaluated."},
        {"bonus_currency", T::text, "", "a currency code or empty", "The bonus rules' currency."},
    };
}

// Withdrawn participants are in no file (withdrawal/participant_erasure.hpp);
// only their number is told, in the codebook.
std::int64_t withdrawn_count(SQLite::Database& db, const ExportOptions& options)
{
    if (!has_tables(db, {"withdrawals"})) {
        return 0;
    }
    SQLite::Statement q(db, "SELECT COUNT(*) FROM withdrawals WHERE ?1 IS NULL OR study = ?1");
    bind_study(q, options);
    q.executeStep();
    return q.getColumn(0).getInt64();
}

std::vector<ColumnSpec> participant_columns(SQLite::Database& db, const ExportOptions& options)
{
    std::vector<ColumnSpec> c = fixed_columns();
    if (const std::int64_t n = withdrawn_count(db, options); n > 0) {
        c.front().meaning += " " + std::to_string(n) + (n == 1 ? " participant" : " participants") +
                             " withdrew; their data are deleted from every file and every count.";
    }
    for (auto& item : survey_item_columns(db, options)) {
        c.push_back(std::move(item.spec));
    }
    return c;
}

// One answer as the column's type (see survey_items.hpp).
Cell answer_cell(const SQLite::Column& json_type, const SQLite::Column& value, const SQLite::Column& raw,
                 ColumnType type)
{
    if (raw.isNull()) {
        return Cell{Null{}};
    }
    if (type == ColumnType::integer) {
        return Cell{static_cast<std::int64_t>(value.getInt64())};
    }
    if (type == ColumnType::real) {
        return Cell{value.getDouble()};
    }
    return json_type.getString() == "text" ? Cell{value.getString()} : Cell{raw.getString()};
}

std::size_t write_participants(SQLite::Database& db, const ExportOptions& options,
                               const std::vector<ColumnSpec>& columns, CsvWriter& csv, const Progress& progress)
{
    if (!has_tables(db, tables())) {
        return 0;
    }
    SQLite::Statement total(db, "SELECT COUNT(*) FROM participants p WHERE " + participant_match(db, options, "p"));
    bind_study(total, options);
    ProgressCounter counter(progress, "participants.csv", count_of(total));
    // A database from before migration 0011 (read-only here, so not
    // migrated) has no device facts: their cells stay empty.
    const std::string devices = has_tables(db, {"participant_devices"})
                                    ? "participant_devices"
                                    : "(SELECT NULL AS participant_id, NULL AS user_agent, NULL AS viewport_width, "
                                      "NULL AS viewport_height, NULL AS device_pixel_ratio, NULL AS frame_interval_ms, "
                                      "NULL AS frames_measured, NULL AS primary_pointer, NULL AS any_fine_pointer, "
                                      "NULL AS max_touch_points, NULL AS visibility_api, NULL AS requirements_checked, "
                                      "NULL AS unmet WHERE 0)";
    SQLite::Statement rows(db, "SELECT p.participant_id, p.study, p.source, p.status, p.cell, p.cell_label, "
                               "json_extract(p.flow, '$.orders'), p.current_phase, c.version, c.agreed, p.created_us, "
                               "p.assigned_us, p.finished_us, p.last_active_us, p.finished_us - p.created_us, "
                               "(SELECT SUM(time_on_page_ms) FROM phase_results r WHERE r.participant_id = p.participant_id), "
                               "(SELECT COUNT(*) FROM training_sessions t WHERE t.participant_id = p.participant_id), "
                               "d.user_agent, d.viewport_width, d.viewport_height, d.device_pixel_ratio, "
                               "d.frame_interval_ms, d.frames_measured, d.primary_pointer, d.any_fine_pointer, "
                               "d.max_touch_points, d.visibility_api, CASE WHEN d.requirements_checked = 1 THEN d.unmet END "
                               "FROM participants p LEFT JOIN consents c ON c.participant_id = p.participant_id "
                               "LEFT JOIN " + devices + " d ON d.participant_id = p.participant_id "
                               "WHERE " + participant_match(db, options, "p") + " ORDER BY p.participant_id");
    bind_study(rows, options);
    SQLite::Statement bonuses(db, "SELECT amount, currency, eligible FROM bonuses WHERE participant_id = ? "
                                  "ORDER BY rule_id");
    SQLite::Statement answers(db, std::string("SELECT COALESCE(r.phase_id, 'phase' || s.phase_index) || '.' || "
                                              "s.item_id, json_type(s.value), json_extract(s.value, '$'), s.value") +
                                      responses_from_sql() + "WHERE s.participant_id = ?");
    const std::size_t fixed = fixed_columns().size();
    std::map<std::string, std::size_t> item_index;
    for (std::size_t i = fixed; i < columns.size(); ++i) {
        item_index[columns[i].name] = i;
    }
    std::vector<Cell> cells(columns.size());
    while (rows.executeStep()) {
        const std::string id = rows.getColumn(0).getString();
        for (std::size_t i = 0; i + 2 < fixed; ++i) {
            cells[i] = typed_cell(rows.getColumn(static_cast<int>(i)), columns[i], "participants.csv");
        }
        bonuses.reset();
        bonuses.bind(1, id);
        std::optional<std::int64_t> cents;
        std::optional<std::string> currency;
        while (bonuses.executeStep()) {
            const auto amount = parse_cents(bonuses.getColumn(0).getString());
            if (!amount) {
                throw std::runtime_error("participants.csv: bonus amount '" + bonuses.getColumn(0).getString() +
                                         "' is not a decimal amount");
            }
            cents = cents.value_or(0) + (bonuses.getColumn(2).getInt() == 1 ? *amount : 0);
            currency = bonuses.getColumn(1).getString();
        }
        cells[fixed - 2] = cell(cents);
        cells[fixed - 1] = cell(currency);
        for (std::size_t i = fixed; i < cells.size(); ++i) {
            cells[i] = Cell{Null{}};
        }
        answers.reset();
        answers.bind(1, id);
        while (answers.executeStep()) {
            const auto it = item_index.find(answers.getColumn(0).getString());
            if (it != item_index.end()) {
                cells[it->second] =
                    answer_cell(answers.getColumn(1), answers.getColumn(2), answers.getColumn(3), columns[it->second].type);
            }
        }
        csv.write_row(cells);
        counter.row();
    }
    return counter.finish();
}

} // namespace

ExportFile participants_file()
{
    return ExportFile{"participants.csv",
                      "One row per participant: condition, orders, outcome, durations, bonus, and every survey "
                      "answer in wide form (one column <phase_id>.<item_id> per item).",
                      participant_columns, write_participants};
}

} // namespace clicker::exporting
