// payments.csv: the only file with external (panel) IDs, for paying people:
// its first two columns are Prolific's bulk-bonus format
// (participant_id,amount), and every row is also the completion list (who
// completed, screened out, ...). It deliberately holds no research UUID, so
// it cannot link panel IDs to research data.
#include "server/export/cells.hpp"
#include "server/export/files.hpp"
#include "server/export/money.hpp"
#include "server/export/query_rows.hpp"

#include <SQLiteCpp/Database.h>
#include <SQLiteCpp/Statement.h>

#include <stdexcept>

namespace clicker::exporting {

namespace {

using T = ColumnType;

std::vector<ColumnSpec> payment_columns()
{
    return {
        {"participant_id", T::text, "", "an external ID",
         "The panel's ID (Prolific PID, MTurk workerId, panel id): the first column of Prolific's bulk bonus."},
        {"amount", T::text, "the currency column's currency", "a decimal amount with two decimals, or empty",
         "The bonus to pay (sum of the eligible rules); empty when there is none. Prolific bulk bonus: paste "
         "participant_id,amount of the prolific rows with an amount."},
        {"currency", T::text, "", "a currency code or empty", "The bonus's currency."},
        {"source", T::text, "", "prolific, panel, mturk, direct", "The panel."},
        {"study", T::text, "", "a study name", "The study."},
        {"status", T::text, "", "started, active, completed, screened_out, excluded, declined, abandoned",
         "The participation's outcome."},
        {"completed", T::boolean, "", "0, 1", "1 when the participant completed the study (the completion list)."},
        {"study_ref", T::text, "", "text or empty", "The panel's study reference (Prolific STUDY_ID, MTurk hitId)."},
        {"session_ref", T::text, "", "text or empty",
         "The panel's session reference (Prolific SESSION_ID, MTurk assignmentId)."},
        {"finished_us", T::integer, "us since the Unix epoch", "empty while unfinished", "When the participation ended."},
    };
}

std::size_t write_payments(SQLite::Database& db, const ExportOptions& options, const std::vector<ColumnSpec>&,
                           CsvWriter& csv, const Progress& progress)
{
    if (!has_tables(db, {"participants", "external_ids", "bonuses"})) {
        return 0;
    }
    const std::string from = " FROM external_ids x JOIN participants p ON p.participant_id = x.participant_id "
                             " WHERE " + participant_match(db, options, "p") + " ";
    SQLite::Statement total(db, "SELECT COUNT(*)" + from);
    bind_study(total, options);
    ProgressCounter counter(progress, "payments.csv", count_of(total));
    SQLite::Statement rows(db, "SELECT x.external_id, x.source, x.study, p.status, x.study_ref, x.session_ref, "
                               "p.finished_us, p.participant_id" +
                                   from + "ORDER BY x.source, x.study, x.external_id");
    bind_study(rows, options);
    SQLite::Statement bonuses(db, "SELECT amount, currency, eligible FROM bonuses WHERE participant_id = ? "
                                  "ORDER BY rule_id");
    const auto text = [](const SQLite::Column& c) { return c.isNull() ? Cell{Null{}} : Cell{c.getString()}; };
    while (rows.executeStep()) {
        bonuses.reset();
        bonuses.bind(1, rows.getColumn(7).getString());
        std::int64_t cents = 0;
        std::optional<std::string> currency;
        while (bonuses.executeStep()) {
            const auto amount = parse_cents(bonuses.getColumn(0).getString());
            if (!amount) {
                throw std::runtime_error("payments.csv: bonus amount '" + bonuses.getColumn(0).getString() +
                                         "' is not a decimal amount");
            }
            if (bonuses.getColumn(2).getInt() == 1) {
                cents += *amount;
                currency = bonuses.getColumn(1).getString();
            }
        }
        const std::string status = rows.getColumn(3).getString();
        csv.write_row({text(rows.getColumn(0)), cents > 0 ? Cell{format_cents(cents)} : Cell{Null{}},
                       cents > 0 ? cell(currency) : Cell{Null{}}, text(rows.getColumn(1)), text(rows.getColumn(2)),
                       Cell{status}, cell(status == "completed"), text(rows.getColumn(4)), text(rows.getColumn(5)),
                       rows.getColumn(6).isNull() ? Cell{Null{}} : Cell{rows.getColumn(6).getInt64()}});
        counter.row();
    }
    return counter.finish();
}

} // namespace

ExportFile payments_file()
{
    return ExportFile{"payments.csv",
                      "The only file with external IDs: bonuses in Prolific's bulk-bonus format "
                      "(participant_id,amount) and the completion list.",
                      [](SQLite::Database&, const ExportOptions&) { return payment_columns(); }, write_payments};
}

} // namespace clicker::exporting
