#include "server/export/block_summary.hpp"

#include "server/export/query_rows.hpp"
#include "server/metrics/map_task.hpp"

#include <SQLiteCpp/Database.h>
#include <SQLiteCpp/Statement.h>


namespace clicker::exporting {

BlockSummary summarise_block(SQLite::Database& db, const TrainingBlock& block, const ExportOptions& options)
{
    BlockSummary s;
    s.block = block;
    SQLite::Statement steps(db, "SELECT sent_us, interval_ms, credited_value, optimal, beliefs FROM training_steps "
                                "WHERE session_id = ? ORDER BY step_index");
    steps.bind(1, block.session_id);
    std::vector<metrics::BlockStep> block_steps;
    std::vector<metrics::JudgedStep> judged;
    bool map_known = block.target_task.has_value() && !block.target_task->empty();
    while (steps.executeStep()) {
        metrics::BlockStep step;
        step.sent_us = steps.getColumn(0).getInt64();
        step.interval_ms = steps.getColumn(1).getDouble();
        step.feedback = steps.getColumn(2).getInt();
        if (map_known) {
            const auto verdict = steps.getColumn(4).isNull()
                                     ? metrics::MapVerdict::unknown
                                     : metrics::map_verdict(steps.getColumn(4).getText(), *block.target_task);
            map_known = verdict != metrics::MapVerdict::unknown;
            step.map_is_target = verdict == metrics::MapVerdict::target;
            step.map_tie = verdict == metrics::MapVerdict::tie;
        }
        if (!steps.getColumn(3).isNull()) {
            const bool optimal = steps.getColumn(3).getInt() == 1;
            ++s.scored_actions;
            s.optimal_actions += optimal ? 1 : 0;
            judged.push_back(metrics::JudgedStep{optimal, step.feedback});
        }
        block_steps.push_back(step);
    }
    s.metrics = metrics::block_metrics(block_steps, options.fast_below_ms);
    s.map_known = map_known && !block_steps.empty();
    if (!s.map_known) {
        s.metrics.trained = false;
        s.metrics.first_optimal_step.reset();
        s.metrics.actions_to_optimal.reset();
        s.metrics.wall_time_to_optimal_us.reset();
        s.metrics.stable_optimal_step.reset();
        s.metrics.actions_to_stable_optimal.reset();
        s.metrics.wall_time_to_stable_optimal_us.reset();
        s.metrics.map_ties = 0;
    }
    s.strategy = metrics::estimate_strategy(judged);
    s.halves = metrics::strategy_switch(judged);
    SQLite::Statement presses(db, "SELECT value, correct, COUNT(*) FROM training_feedback WHERE session_id = ? "
                                  "GROUP BY value, correct");
    presses.bind(1, block.session_id);
    while (presses.executeStep()) {
        const auto n = static_cast<std::size_t>(presses.getColumn(2).getInt64());
        (presses.getColumn(0).getInt() > 0 ? s.reward_presses : s.punish_presses) += n;
        if (!presses.getColumn(1).isNull()) {
            (presses.getColumn(1).getInt() == 1 ? s.correct_presses : s.wrong_presses) += n;
        }
    }
    SQLite::Statement suggestions(db, "SELECT correct, COUNT(*) FROM training_suggestions WHERE session_id = ? "
                                      "GROUP BY correct");
    suggestions.bind(1, block.session_id);
    while (suggestions.executeStep()) {
        const auto n = static_cast<std::size_t>(suggestions.getColumn(1).getInt64());
        s.suggestions += n;
        if (!suggestions.getColumn(0).isNull()) {
            (suggestions.getColumn(0).getInt() == 1 ? s.correct_suggestions : s.wrong_suggestions) += n;
        }
    }
    return s;
}

std::vector<BlockSummary> block_summaries(SQLite::Database& db, const ExportOptions& options)
{
    std::vector<BlockSummary> out;
    if (!has_tables(db, training_tables())) {
        return out;
    }
    for (const TrainingBlock& b : load_training_blocks(db, options)) {
        out.push_back(summarise_block(db, b, options));
    }
    return out;
}

} // namespace clicker::exporting
