#include "server/simulate/metrics_table.hpp"

#include "server/metrics/block_metrics.hpp"
#include "server/storage/database.hpp"

#include <SQLiteCpp/Database.h>
#include <SQLiteCpp/Statement.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <map>
#include <sstream>

namespace clicker::simulate {

using nlohmann::json;

namespace {

// Splits "fast" from "slow" steps as need-for-speed does (the middle of 0.5-2.0 s).
constexpr std::int64_t fast_below_ms = 1250;

std::string number(double v, int decimals)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
    return buf;
}

// The condition a block ran in, as the table names it: its speed model, and
// for an adaptive speed the cell's `adaptive=` level (with or without the
// speed instructions in need-for-speed), the one factor not visible in the block.
std::string condition_of(const json& block, const std::string& cell_label)
{
    const json speed = block.value("speed", json::object());
    const std::string model = speed.value("model", "?");
    if (model == "fixed") {
        return "constant " + number(speed.value("interval_ms", 0.0), 0) + " ms";
    }
    std::string out = model + " " + number(speed.value("theta_f_ms", 500.0), 0) + "-" +
                      number(speed.value("theta_s_ms", 2000.0), 0) + " ms";
    const auto at = cell_label.find("adaptive=");
    if (at != std::string::npos) {
        const auto from = at + std::string("adaptive=").size();
        out += " [" + cell_label.substr(from, cell_label.find(',', from) - from) + "]";
    }
    return out;
}

bool map_is(const std::string& beliefs, const std::string& target)
{
    const json b = json::parse(beliefs, nullptr, false);
    if (!b.is_object() || b.empty()) {
        return false;
    }
    std::string best;
    double p = -1.0;
    for (const auto& [task, v] : b.items()) {
        if (v.is_number() && v.get<double>() > p) {
            p = v.get<double>();
            best = task;
        }
    }
    return best == target;
}

struct Sums {
    int blocks = 0, trained = 0, reached = 0;
    double seconds = 0, actions_to = 0, actions = 0, feedback = 0;
};

} // namespace

std::vector<MetricsRow> metrics_table(const std::filesystem::path& db_file,
                                      const std::vector<learner::cleanup::Environment>& environments)
{
    const auto db = storage::open_database(db_file, storage::Access::read_only);
    SQLite::Statement sessions(*db, "SELECT s.session_id, s.block, coalesce(p.cell_label, '') FROM training_sessions s "
                                    "JOIN participants p ON p.participant_id = s.participant_id "
                                    "WHERE s.phase_type = 'training' AND s.ended_us IS NOT NULL "
                                    "AND s.stop_reason <> 'abandoned' ORDER BY s.created_us, s.session_id");
    SQLite::Statement steps(*db, "SELECT sent_us, interval_ms, credited_value, coalesce(beliefs, '') FROM training_steps "
                                 "WHERE session_id = ? ORDER BY step_index");
    std::map<std::pair<std::string, std::string>, Sums> sums;
    while (sessions.executeStep()) {
        const json block = json::parse(sessions.getColumn(1).getString(), nullptr, false);
        // Its metrics (final MAP task, first optimal policy) are Cleanup's goal-directed ones.
        if (!block.is_object() || block.value("domain", "") != "cleanup") {
            continue;
        }
        // The block's target task, else its environment's true task (what the block defaults to).
        std::string target = block.value("target_task", "");
        for (const auto& env : environments) {
            if (target.empty() && env.command == block.value("environment", "")) {
                target = env.true_task;
            }
        }
        steps.bind(1, sessions.getColumn(0).getString());
        std::vector<metrics::BlockStep> rows;
        std::vector<std::string> beliefs;
        while (steps.executeStep()) {
            metrics::BlockStep s;
            s.sent_us = steps.getColumn(0).getInt64();
            s.interval_ms = static_cast<std::int64_t>(steps.getColumn(1).getDouble());
            s.feedback = steps.getColumn(2).getInt();
            beliefs.push_back(steps.getColumn(3).getString());
            rows.push_back(s);
        }
        steps.reset();
        for (std::size_t i = 0; i < rows.size(); ++i) {
            rows[i].map_is_target = map_is(beliefs[i], target);
        }
        const auto m = metrics::block_metrics(rows, fast_below_ms);
        auto& s = sums[{condition_of(block, sessions.getColumn(2).getString()), block.value("environment", "")}];
        ++s.blocks;
        s.trained += m.trained ? 1 : 0;
        if (m.wall_time_to_optimal_us) {
            ++s.reached;
            s.seconds += static_cast<double>(*m.wall_time_to_optimal_us) / 1e6;
            s.actions_to += static_cast<double>(*m.actions_to_optimal);
        }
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
        if (s.reached > 0) {
            r.mean_seconds_to_optimal = s.seconds / s.reached;
            r.mean_actions_to_optimal = s.actions_to / s.reached;
        }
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
         "actions | explicit feedback |\n|---|---|---:|---:|---:|---:|---:|---:|\n";
    for (const auto& r : rows) {
        o << "| " << r.condition << " | " << r.environment << " | " << r.blocks << " | "
          << number(100.0 * r.trained / std::max(r.blocks, 1), 1) << "% | "
          << (r.mean_seconds_to_optimal ? number(*r.mean_seconds_to_optimal, 1) : std::string("-")) << " | "
          << (r.mean_actions_to_optimal ? number(*r.mean_actions_to_optimal, 1) : std::string("-")) << " | "
          << number(r.mean_actions, 1) << " | " << number(r.mean_explicit_feedback, 1) << " |\n";
    }
    return o.str();
}

} // namespace clicker::simulate
