// blocks.csv: one row per training block with the papers' metrics
// (server/export/block_summary.hpp computes them).
#include "server/export/block_summary.hpp"
#include "server/export/cells.hpp"
#include "server/export/files.hpp"
#include "server/export/query_rows.hpp"

#include <SQLiteCpp/Database.h>
#include <SQLiteCpp/Statement.h>

namespace clicker::exporting {

namespace {

using T = ColumnType;

std::vector<ColumnSpec> block_columns()
{
    std::vector<ColumnSpec> c = block_context_columns();
    const std::vector<ColumnSpec> own{
        {"phase_type", T::text, "", "tutorial, practice, training, ...", "The phase type that ran the block."},
        {"speed_condition", T::text, "", "constant 500 ms, sigmoid 500-2000 ms [instructed], ...",
         "The speed as the papers' figures group blocks: constant and its interval, or the adaptive model and its "
         "range, with the participant's `adaptive` factor level when the design has one (Peng et al. Figures 4-6)."},
        {"started_us", T::integer, "us since the Unix epoch", "", "When the session was created."},
        {"ended_us", T::integer, "us since the Unix epoch", "empty while running", "When the block ended."},
        {"stop_reason", T::text, "", "finish_button, step_limit, time_limit, learned, verified, abandoned, ...",
         "Why the block ended; empty while it runs."},
        {"passed", T::boolean, "", "0, 1, empty", "Whether the block counted as passed (verification blocks)."},
        {"total_actions", T::integer, "", ">= 0", "Steps the agent took in the block."},
        {"trained", T::boolean, "", "0, 1, empty",
         "Accuracy (Peng et al. Figure 4): 1 when the learner's MAP task after the last step is the target task; "
         "empty when the learner stores no task marginal or the target is unknown."},
        {"first_optimal_step", T::integer, "", ">= 0 or empty",
         "The first step (0-based) after which the MAP task is the target (strict maximum), the paper's \"first "
         "discovers an optimal policy\"; empty when never reached or unknown."},
        {"actions_to_optimal", T::integer, "", ">= 1 or empty",
         "Actions until the first optimal policy, that step included (first_optimal_step + 1)."},
        {"wall_time_to_optimal_us", T::integer, "us", ">= 0 or empty",
         "sent_us of the first optimal step minus sent_us of the block's first step."},
        {"stable_optimal_step", T::integer, "", ">= 0 or empty",
         "The first step (0-based) from which the MAP task is the target and stays so to the end of the block; "
         "empty when the last step's MAP task is not the target, or unknown."},
        {"actions_to_stable_optimal", T::integer, "", ">= 1 or empty", "stable_optimal_step + 1."},
        {"wall_time_to_stable_optimal_us", T::integer, "us", ">= 0 or empty",
         "sent_us of the stable optimal step minus sent_us of the block's first step."},
        {"map_ties", T::integer, "", ">= 0 or empty",
         "Steps after which the target shared the largest probability with another task (not counted as MAP = "
         "target, e.g. the uniform prior); empty when the MAP task is unknown."},
        {"explicit_feedback", T::integer, "", ">= 0", "Steps whose credited feedback was not 0."},
        {"explicit_feedback_fast", T::integer, "", ">= 0",
         "Of those, steps whose interval was below the fast threshold (Figure 6; fast_below_ms)."},
        {"explicit_feedback_slow", T::integer, "", ">= 0", "Of those, the other steps."},
        {"fast_steps", T::integer, "", ">= 0", "Steps whose interval was below the fast threshold."},
        {"slow_steps", T::integer, "", ">= 0", "The other steps."},
        {"fast_below_ms", T::real, "ms", "> 0", "The threshold that splits fast from slow steps."},
        {"reward_presses", T::integer, "", ">= 0", "Every reward press of the block."},
        {"punish_presses", T::integer, "", ">= 0", "Every punish press of the block."},
        {"correct_presses", T::integer, "", ">= 0",
         "Presses scored correct: a reward of an optimal action or a punishment of a non-optimal one "
         "(Raza et al. Table 2)."},
        {"wrong_presses", T::integer, "", ">= 0", "Presses scored wrong (unscored presses count in neither)."},
        {"suggestions", T::integer, "", ">= 0", "Action suggestions given in the block (action-input blocks)."},
        {"correct_suggestions", T::integer, "", ">= 0", "Suggestions of an action optimal for the target task."},
        {"wrong_suggestions", T::integer, "", ">= 0", "Suggestions of a non-optimal action."},
        {"scored_actions", T::integer, "", ">= 0", "Steps scored against the target task (optimal not empty)."},
        {"optimal_actions", T::integer, "", ">= 0", "Of those, optimal actions."},
        {"mu_plus", T::real, "", "0 to 1 or empty",
         "Loftin et al.: the fraction of optimal (correct) actions that got no explicit feedback; empty without "
         "a scored correct action."},
        {"mu_minus", T::real, "", "0 to 1 or empty",
         "Loftin et al.: the fraction of non-optimal actions that got no explicit feedback; empty without a "
         "scored incorrect action."},
        {"strategy", T::text, "", "R+/P+, R+/P-, R-/P+, R-/P-, or empty",
         "R+ when mu_plus < 0.5 else R-; P+ when mu_minus < 0.5 else P-; empty when either is empty."},
        {"trainer_error", T::real, "", "0 to 1 or empty",
         "The fraction of explicit feedback on scored steps that contradicts the action (a punishment of an "
         "optimal action or a reward of a non-optimal one); empty without such feedback."},
        {"strategy_first_half", T::text, "", "R+/P+, R+/P-, R-/P+, R-/P-, or empty",
         "Loftin et al. Table II: the strategy over the first half of the scored steps."},
        {"strategy_second_half", T::text, "", "R+/P+, R+/P-, R-/P+, R-/P-, or empty",
         "The strategy over the second half (the middle step of an odd count belongs here)."},
    };
    c.insert(c.end(), own.begin(), own.end());
    return c;
}

std::size_t write_blocks(SQLite::Database& db, const ExportOptions& options, const std::vector<ColumnSpec>& columns,
                         CsvWriter& csv, const Progress& progress)
{
    if (!has_tables(db, training_tables())) {
        return 0;
    }
    const std::vector<TrainingBlock> blocks = load_training_blocks(db, options);
    ProgressCounter counter(progress, "blocks.csv", blocks.size());
    std::vector<Cell> cells(columns.size());
    const std::size_t context = block_context_columns().size();
    for (const TrainingBlock& b : blocks) {
        const BlockSummary s = summarise_block(db, b, options);
        const metrics::BlockMetrics& m = s.metrics;
        block_context_cells(b, cells);
        std::size_t i = context;
        cells[i++] = Cell{b.phase_type};
        cells[i++] = b.speed_condition.empty() ? Cell{Null{}} : Cell{b.speed_condition};
        cells[i++] = Cell{b.created_us};
        cells[i++] = cell(b.ended_us);
        cells[i++] = cell(b.stop_reason);
        cells[i++] = cell(b.passed);
        cells[i++] = cell(m.total_actions);
        cells[i++] = s.map_known ? cell(m.trained) : Cell{Null{}};
        cells[i++] = cell(m.first_optimal_step);
        cells[i++] = cell(m.actions_to_optimal);
        cells[i++] = cell(m.wall_time_to_optimal_us);
        cells[i++] = cell(m.stable_optimal_step);
        cells[i++] = cell(m.actions_to_stable_optimal);
        cells[i++] = cell(m.wall_time_to_stable_optimal_us);
        cells[i++] = s.map_known ? cell(m.map_ties) : Cell{Null{}};
        cells[i++] = cell(m.explicit_feedback);
        cells[i++] = cell(m.explicit_feedback_fast);
        cells[i++] = cell(m.explicit_feedback_slow);
        cells[i++] = cell(m.fast_steps);
        cells[i++] = cell(m.slow_steps);
        cells[i++] = Cell{options.fast_below_ms};
        cells[i++] = cell(s.reward_presses);
        cells[i++] = cell(s.punish_presses);
        cells[i++] = cell(s.correct_presses);
        cells[i++] = cell(s.wrong_presses);
        cells[i++] = cell(s.suggestions);
        cells[i++] = cell(s.correct_suggestions);
        cells[i++] = cell(s.wrong_suggestions);
        cells[i++] = cell(s.scored_actions);
        cells[i++] = cell(s.optimal_actions);
        cells[i++] = cell(s.strategy.mu_plus);
        cells[i++] = cell(s.strategy.mu_minus);
        cells[i++] = s.strategy.strategy.empty() ? Cell{Null{}} : Cell{s.strategy.strategy};
        cells[i++] = cell(s.strategy.error);
        const auto strategy_cell = [](const std::string& name) { return name.empty() ? Cell{Null{}} : Cell{name}; };
        cells[i++] = strategy_cell(s.halves.begin.strategy);
        cells[i++] = strategy_cell(s.halves.end.strategy);
        csv.write_row(cells);
        counter.row();
    }
    return counter.finish();
}

} // namespace

ExportFile blocks_file()
{
    return ExportFile{"blocks.csv", "One row per training block with the papers' metrics.",
                      [](SQLite::Database&, const ExportOptions&) { return block_columns(); }, write_blocks};
}

} // namespace clicker::exporting
