#include "server/export/block_summary.hpp"

#include "server/export/query_rows.hpp"

#include <SQLiteCpp/Database.h>
#include <SQLiteCpp/Statement.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <charconv>
#include <string_view>

namespace clicker::exporting {

namespace {

std::size_t skip_space(std::string_view t, std::size_t i)
{
    while (i < t.size() && (t[i] == ' ' || t[i] == '\t' || t[i] == '\n' || t[i] == '\r')) {
        ++i;
    }
    return i;
}

// The flat objects the learners store ({"task":0.25,...}) read without
// building a JSON tree: blocks.csv reads one per step. Returns nullopt (use
// the full parser) for anything else: escapes, nesting, non-numbers.
std::optional<std::optional<bool>> flat_map_is_target(std::string_view t, std::string_view target)
{
    std::size_t i = skip_space(t, 0);
    if (i >= t.size() || t[i] != '{') {
        return std::nullopt;
    }
    i = skip_space(t, i + 1);
    std::optional<double> p;
    double best_other = -1.0;
    bool other = false;
    if (i < t.size() && t[i] == '}') {
        ++i;
    } else {
        while (true) {
            if (i >= t.size() || t[i] != '"') {
                return std::nullopt;
            }
            const std::size_t end = t.find('"', i + 1);
            if (end == std::string_view::npos) {
                return std::nullopt;
            }
            const std::string_view key = t.substr(i + 1, end - i - 1);
            if (key.find('\\') != std::string_view::npos) {
                return std::nullopt;
            }
            i = skip_space(t, end + 1);
            if (i >= t.size() || t[i] != ':') {
                return std::nullopt;
            }
            i = skip_space(t, i + 1);
            double value = 0;
            const auto parsed = std::from_chars(t.data() + i, t.data() + t.size(), value);
            if (parsed.ec != std::errc()) {
                return std::nullopt;
            }
            i = skip_space(t, static_cast<std::size_t>(parsed.ptr - t.data()));
            if (key == target) {
                p = value;
            } else {
                best_other = other ? std::max(best_other, value) : value;
                other = true;
            }
            if (i < t.size() && t[i] == ',') {
                i = skip_space(t, i + 1);
                continue;
            }
            if (i < t.size() && t[i] == '}') {
                ++i;
                break;
            }
            return std::nullopt;
        }
    }
    if (skip_space(t, i) != t.size()) {
        return std::nullopt;
    }
    if (!p) {
        return std::optional<bool>{};
    }
    return std::optional<bool>{!other || *p > best_other};
}

} // namespace

std::optional<bool> map_is_target(const std::string& beliefs_json, const std::string& target)
{
    if (const auto fast = flat_map_is_target(beliefs_json, target)) {
        return *fast;
    }
    const auto beliefs = nlohmann::json::parse(beliefs_json, nullptr, false);
    if (!beliefs.is_object()) {
        return std::nullopt;
    }
    const auto it = beliefs.find(target);
    if (it == beliefs.end() || !it->is_number()) {
        return std::nullopt;
    }
    const double p = it->get<double>();
    for (const auto& [task, q] : beliefs.items()) {
        if (task != target && (!q.is_number() || q.get<double>() >= p)) {
            return false;
        }
    }
    return true;
}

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
            const auto target = steps.getColumn(4).isNull()
                                    ? std::nullopt
                                    : map_is_target(steps.getColumn(4).getString(), *block.target_task);
            map_known = target.has_value();
            step.map_is_target = target.value_or(false);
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
