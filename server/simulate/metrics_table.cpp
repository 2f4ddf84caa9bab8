#include "server/simulate/metrics_table.hpp"

#include "server/export/block_summary.hpp"
#include "server/export/study_targets.hpp"
#include "server/simulate/fixed_number.hpp"
#include "server/storage/database.hpp"
#include "server/study/study.hpp"

#include <SQLiteCpp/Database.h>

#include <algorithm>
#include <map>
#include <sstream>

namespace clicker::simulate {

namespace {

struct Sums {
    int blocks = 0, trained = 0, reached = 0, stable = 0, ties = 0;
    double seconds = 0, actions_to = 0, stable_seconds = 0, stable_actions = 0, actions = 0, feedback = 0;
};

std::optional<double> mean(double sum, int n) { return n > 0 ? std::optional<double>(sum / n) : std::nullopt; }

} // namespace

std::vector<MetricsRow> metrics_table(const std::filesystem::path& db_file, const study::Study& study)
{
    const auto db = storage::open_database(db_file, storage::Access::read_only);
    exporting::ExportOptions options;
    options.study = study.name;
    exporting::add_target_tasks(study, options);
    std::map<std::pair<std::string, std::string>, Sums> sums;
    for (const auto& b : exporting::block_summaries(*db, options)) {
        // The goal-directed metrics (final MAP task, first optimal policy) are Cleanup's.
        const auto& block = b.block;
        if (block.phase_type != "training" || !block.ended_us || block.stop_reason.value_or("") == "abandoned" ||
            !b.map_known) {
            continue;
        }
        const auto& m = b.metrics;
        auto& s = sums[{block.speed_condition, block.environment.value_or("")}];
        ++s.blocks;
        s.trained += m.trained ? 1 : 0;
        if (m.wall_time_to_optimal_us) {
            ++s.reached;
            s.seconds += static_cast<double>(*m.wall_time_to_optimal_us) / 1e6;
            s.actions_to += static_cast<double>(*m.actions_to_optimal);
        }
        if (m.wall_time_to_stable_optimal_us) {
            ++s.stable;
            s.stable_seconds += static_cast<double>(*m.wall_time_to_stable_optimal_us) / 1e6;
            s.stable_actions += static_cast<double>(*m.actions_to_stable_optimal);
        }
        s.ties += static_cast<int>(m.map_ties);
        s.actions += static_cast<double>(m.total_actions);
        s.feedback += static_cast<double>(m.explicit_feedback);
    }
    std::vector<MetricsRow> out;
    for (const auto& [key, s] : sums) {
        MetricsRow r;
        r.condition = key.first;
        r.environment = key.second;
        r.blocks = s.blocks;
        r.trained = s.trained;
        r.reached_optimal = s.reached;
        r.mean_seconds_to_optimal = mean(s.seconds, s.reached);
        r.mean_actions_to_optimal = mean(s.actions_to, s.reached);
        r.reached_stable = s.stable;
        r.mean_seconds_to_stable = mean(s.stable_seconds, s.stable);
        r.mean_actions_to_stable = mean(s.stable_actions, s.stable);
        r.ties = s.ties;
        r.mean_actions = s.actions / s.blocks;
        r.mean_explicit_feedback = s.feedback / s.blocks;
        out.push_back(r);
    }
    return out;
}

std::string format_metrics_table(const std::vector<MetricsRow>& rows)
{
    std::ostringstream o;
    o << "| condition | environment | blocks | accuracy | wall time to first optimal policy (s) | actions to it | "
         "reached it | wall time to stable optimal policy (s) | actions to it | actions | explicit feedback |\n"
         "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const auto& r : rows) {
        o << "| " << r.condition << " | " << r.environment << " | " << r.blocks << " | "
          << fixed_number(100.0 * r.trained / std::max(r.blocks, 1), 1) << "% | " << fixed_number(r.mean_seconds_to_optimal, 1)
          << " | " << fixed_number(r.mean_actions_to_optimal, 1) << " | " << r.reached_optimal << " | "
          << fixed_number(r.mean_seconds_to_stable, 1) << " | " << fixed_number(r.mean_actions_to_stable, 1) << " | "
          << fixed_number(r.mean_actions, 1) << " | " << fixed_number(r.mean_explicit_feedback, 1) << " |\n";
    }
    return o.str();
}

} // namespace clicker::simulate
