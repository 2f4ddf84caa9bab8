// steps.csv: one row per step of every training block (migrations 0003 and
// 0005), with the presses credited to it, its drawing on the page and its
// scoring. One ordered scan per block of each table (steps, presses,
// suggestions, renders: all read in primary-key or index order) merged here,
// instead of a subquery per row.
#include "server/export/cells.hpp"
#include "server/export/files.hpp"
#include "server/export/query_rows.hpp"

#include <SQLiteCpp/Database.h>
#include <SQLiteCpp/Statement.h>

#include <cmath>

namespace clicker::exporting {

namespace {

using T = ColumnType;

std::vector<ColumnSpec> step_columns()
{
    std::vector<ColumnSpec> c = block_context_columns();
    const std::vector<ColumnSpec> own{
        {"step_index", T::integer, "", ">= 0", "The step's position in its block, from 0."},
        {"state_before", T::text, "", "compact state encoding", "The state the action was chosen in."},
        {"action", T::text, "", "an action name of the domain", "The action the agent took."},
        {"state_after", T::text, "", "compact JSON", "The environment state after the action (positions)."},
        {"entropy", T::real, "", "0 to 1", "The normalised entropy of the learner's action distribution."},
        {"interval_ms", T::real, "ms", "> 0", "The time between this step and the next, from the speed model."},
        {"scheduled_us", T::integer, "us since the Unix epoch", "", "When the step was due."},
        {"sent_us", T::integer, "us since the Unix epoch", "", "When the server handed the step to the connection."},
        {"send_lateness_us", T::integer, "us", ">= 0 normally", "sent_us - scheduled_us."},
        {"drawn_us", T::integer, "us since the Unix epoch", "empty when unknown",
         "When the page finished drawing the step, on the server time line: "
         "(drawn_client_ms - clock_offset_ms) * 1000, rounded. Empty without a render report or clock sample."},
        {"drawn_client_ms", T::real, "ms (page clock)", "empty when unknown",
         "The page's performance.now() after drawing the step, as reported."},
        {"clock_offset_ms", T::real, "ms", "",
         "The session's page clock minus server time line, from the clock sample with the shortest round trip."},
        {"closed_us", T::integer, "us since the Unix epoch", "", "When the step's feedback window closed."},
        {"paused_us", T::integer, "us", ">= 0", "Time the block was paused inside the step's window."},
        {"credited_feedback", T::integer, "", "-1, 0, 1",
         "The feedback the learner received for the step: the value of the last press in its window, 0 when none."},
        {"reward_presses", T::integer, "", ">= 0", "Reward presses credited to the step."},
        {"punish_presses", T::integer, "", ">= 0", "Punish presses credited to the step."},
        {"suggestion_presses", T::integer, "", ">= 0", "Action suggestions (action-input blocks) credited to the step."},
        {"first_press_latency_us", T::integer, "us", "empty when no press",
         "Server receive time of the step's first press minus sent_us."},
        {"press_latency_from_draw_ms", T::real, "ms", "empty when no press or no render report",
         "The first press's page time minus drawn_client_ms (both on the page clock, so no offset is involved)."},
        {"optimal", T::boolean, "", "0, 1, empty",
         "1 when the action is optimal for the target task in state_before; empty when not scored."},
        {"feedback_correct", T::boolean, "", "0, 1, empty",
         "Whether the credited press was correct (a reward of an optimal action or a punishment of a non-optimal "
         "one); empty when no press or not scored."},
    };
    c.insert(c.end(), own.begin(), own.end());
    return c;
}

struct PressAggregate {
    std::int64_t rewards = 0;
    std::int64_t punishes = 0;
    std::optional<std::int64_t> first_received_us;
    std::optional<double> first_client_ms;
    std::optional<std::int64_t> last_correct;
};

// Sets a text cell from a result column, reusing the cell's buffer (one
// allocation per column for the whole export instead of one per row).
void set_text(Cell& cell, const SQLite::Column& column)
{
    const char* text = column.getText();
    const auto size = static_cast<std::size_t>(column.getBytes());
    if (auto* s = std::get_if<std::string>(&cell)) {
        s->assign(text, size);
    } else {
        cell = Cell{std::string(text, size)};
    }
}

std::size_t total_steps(SQLite::Database& db, const ExportOptions& options)
{
    SQLite::Statement q(db, "SELECT COUNT(*) FROM training_steps s JOIN training_sessions t USING (session_id) "
                            "JOIN participants p USING (participant_id) WHERE " + participant_match(db, options, "p"));
    bind_study(q, options);
    return count_of(q);
}

std::size_t write_steps(SQLite::Database& db, const ExportOptions& options, const std::vector<ColumnSpec>& columns,
                        CsvWriter& csv, const Progress& progress)
{
    if (!has_tables(db, training_tables())) {
        return 0;
    }
    ProgressCounter counter(progress, "steps.csv", total_steps(db, options));
    SQLite::Statement steps(db, "SELECT step_index, state_before, action, state_after, entropy, interval_ms, "
                                "scheduled_us, sent_us, closed_us, paused_us, credited_value, optimal "
                                "FROM training_steps WHERE session_id = ? ORDER BY step_index");
    SQLite::Statement presses(db, "SELECT credited_step, value, received_us, client_time_ms, correct "
                                  "FROM training_feedback INDEXED BY training_feedback_by_step "
                                  "WHERE session_id = ? ORDER BY credited_step, client_seq");
    SQLite::Statement suggestions(db, "SELECT credited_step, COUNT(*) FROM training_suggestions "
                                      "WHERE session_id = ? GROUP BY credited_step ORDER BY credited_step");
    SQLite::Statement renders(db, "SELECT step_index, drawn_ms FROM training_renders WHERE session_id = ? "
                                  "ORDER BY step_index");
    const std::size_t context = block_context_columns().size();
    std::vector<Cell> cells(columns.size());
    for (const TrainingBlock& block : load_training_blocks(db, options)) {
        block_context_cells(block, cells);
        for (auto* q : {&steps, &presses, &suggestions, &renders}) {
            q->reset();
            q->bind(1, block.session_id);
        }
        bool more_presses = presses.executeStep();
        bool more_suggestions = suggestions.executeStep();
        bool more_renders = renders.executeStep();
        while (steps.executeStep()) {
            const std::int64_t index = steps.getColumn(0).getInt64();
            const std::int64_t sent = steps.getColumn(7).getInt64();
            PressAggregate agg;
            // Presses credited to steps that were never stored (the block
            // ended first) are skipped by the merge.
            while (more_presses && presses.getColumn(0).getInt64() <= index) {
                if (presses.getColumn(0).getInt64() == index) {
                    (presses.getColumn(1).getInt() > 0 ? agg.rewards : agg.punishes) += 1;
                    if (!agg.first_received_us) {
                        agg.first_received_us = presses.getColumn(2).getInt64();
                        agg.first_client_ms = presses.getColumn(3).getDouble();
                    }
                    agg.last_correct = presses.getColumn(4).isNull()
                                           ? std::nullopt
                                           : std::optional<std::int64_t>(presses.getColumn(4).getInt64());
                }
                more_presses = presses.executeStep();
            }
            std::int64_t suggested = 0;
            while (more_suggestions && suggestions.getColumn(0).getInt64() <= index) {
                if (suggestions.getColumn(0).getInt64() == index) {
                    suggested = suggestions.getColumn(1).getInt64();
                }
                more_suggestions = suggestions.executeStep();
            }
            std::optional<double> drawn_ms;
            while (more_renders && renders.getColumn(0).getInt64() <= index) {
                if (renders.getColumn(0).getInt64() == index) {
                    drawn_ms = renders.getColumn(1).getDouble();
                }
                more_renders = renders.executeStep();
            }
            std::optional<std::int64_t> drawn_us;
            if (drawn_ms && block.clock_offset_ms) {
                drawn_us = std::llround((*drawn_ms - *block.clock_offset_ms) * 1000.0);
            }
            std::size_t i = context;
            cells[i++] = Cell{index};
            set_text(cells[i++], steps.getColumn(1));
            set_text(cells[i++], steps.getColumn(2));
            set_text(cells[i++], steps.getColumn(3));
            cells[i++] = Cell{steps.getColumn(4).getDouble()};
            cells[i++] = Cell{steps.getColumn(5).getDouble()};
            cells[i++] = Cell{steps.getColumn(6).getInt64()};
            cells[i++] = Cell{sent};
            cells[i++] = Cell{sent - steps.getColumn(6).getInt64()};
            cells[i++] = cell(drawn_us);
            cells[i++] = cell(drawn_ms);
            cells[i++] = cell(block.clock_offset_ms);
            cells[i++] = Cell{steps.getColumn(8).getInt64()};
            cells[i++] = Cell{steps.getColumn(9).getInt64()};
            cells[i++] = Cell{steps.getColumn(10).getInt64()};
            cells[i++] = Cell{agg.rewards};
            cells[i++] = Cell{agg.punishes};
            cells[i++] = Cell{suggested};
            cells[i++] = agg.first_received_us ? Cell{*agg.first_received_us - sent} : Cell{Null{}};
            cells[i++] = agg.first_client_ms && drawn_ms ? Cell{*agg.first_client_ms - *drawn_ms} : Cell{Null{}};
            cells[i++] = steps.getColumn(11).isNull() ? Cell{Null{}} : Cell{steps.getColumn(11).getInt64()};
            cells[i++] = cell(agg.last_correct);
            csv.write_row(cells);
            counter.row();
        }
    }
    return counter.finish();
}

} // namespace

ExportFile steps_file()
{
    return ExportFile{"steps.csv",
                      "One row per step the agent took in a training block, with the presses credited to it.",
                      [](SQLite::Database&, const ExportOptions&) { return step_columns(); }, write_steps};
}

} // namespace clicker::exporting
