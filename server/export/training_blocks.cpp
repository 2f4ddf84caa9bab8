#include "server/export/training_blocks.hpp"

#include "server/export/query_rows.hpp"

#include <SQLiteCpp/Database.h>
#include <SQLiteCpp/Statement.h>

#include <nlohmann/json.hpp>

#include <cstdio>

namespace clicker::exporting {

namespace {

using nlohmann::json;

std::optional<std::string> text_at(const json& j, const json::json_pointer& at)
{
    if (j.is_object() && j.contains(at) && j.at(at).is_string()) {
        return j.at(at).get<std::string>();
    }
    return std::nullopt;
}

std::optional<std::string> optional_text(const SQLite::Column& c)
{
    return c.isNull() ? std::nullopt : std::optional<std::string>(c.getString());
}

std::optional<std::int64_t> optional_int(const SQLite::Column& c)
{
    return c.isNull() ? std::nullopt : std::optional<std::int64_t>(c.getInt64());
}

std::string whole_ms(double v)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.0f", v);
    return buf;
}

} // namespace

std::string speed_condition(const json& block, const std::string& cell_label)
{
    const auto speed = block.is_object() ? block.find("speed") : block.end();
    if (!block.is_object() || speed == block.end() || !speed->is_object()) {
        return {};
    }
    const std::string model = speed->value("model", "");
    if (model == "fixed") {
        return "constant " + whole_ms(speed->value("interval_ms", 0.0)) + " ms";
    }
    std::string out = model + " " + whole_ms(speed->value("theta_f_ms", 500.0)) + "-" +
                      whole_ms(speed->value("theta_s_ms", 2000.0)) + " ms";
    const std::string key = "adaptive=";
    const auto at = cell_label.find(key);
    if (at != std::string::npos && (at == 0 || cell_label[at - 1] == ' ' || cell_label[at - 1] == ',')) {
        const auto from = at + key.size();
        const auto to = cell_label.find_first_of(", ", from);
        out += " [" + cell_label.substr(from, to == std::string::npos ? std::string::npos : to - from) + "]";
    }
    return out;
}

const std::vector<std::string>& training_tables()
{
    static const std::vector<std::string> tables{"participants",       "phase_results",          "training_sessions",
                                                 "training_steps",     "training_feedback",      "training_renders",
                                                 "training_clock_samples", "training_suggestions"};
    return tables;
}

std::vector<TrainingBlock> load_training_blocks(SQLite::Database& db, const ExportOptions& options)
{
    // The clock sample with the least round trip is the best offset estimate
    // (SQLite's bare column beside MIN() comes from the minimal row).
    SQLite::Statement q(db, "SELECT t.session_id, t.participant_id, p.study, p.cell_label, r.phase_id, t.phase_index, "
                            "t.attempt, t.phase_type, t.block, c.offset_ms, t.created_us, t.ended_us, t.stop_reason, "
                            "t.passed "
                            "FROM training_sessions t "
                            "LEFT JOIN participants p ON p.participant_id = t.participant_id "
                            "LEFT JOIN phase_results r ON r.participant_id = t.participant_id "
                            "  AND r.phase_index = t.phase_index AND r.attempt = t.attempt "
                            "LEFT JOIN (SELECT session_id, offset_ms, MIN(rtt_us) FROM training_clock_samples "
                            "           GROUP BY session_id) c ON c.session_id = t.session_id "
                            "WHERE " + participant_match(db, options, "p") + " "
                            "ORDER BY t.participant_id, t.phase_index, t.attempt");
    bind_study(q, options);
    std::vector<TrainingBlock> blocks;
    while (q.executeStep()) {
        TrainingBlock b;
        b.session_id = q.getColumn(0).getString();
        b.participant_id = q.getColumn(1).getString();
        b.study = optional_text(q.getColumn(2));
        b.condition = optional_text(q.getColumn(3));
        b.phase_id = optional_text(q.getColumn(4));
        b.phase_index = q.getColumn(5).getInt64();
        b.attempt = q.getColumn(6).getInt64();
        b.phase_type = q.getColumn(7).getString();
        const json block = json::parse(q.getColumn(8).getString(), nullptr, false);
        b.environment = text_at(block, "/environment"_json_pointer);
        b.learner = text_at(block, "/learner/type"_json_pointer);
        b.speed_model = text_at(block, "/speed/model"_json_pointer);
        b.speed_condition = speed_condition(block, b.condition.value_or(""));
        b.target_task = text_at(block, "/target_task"_json_pointer);
        if ((!b.target_task || b.target_task->empty()) && b.study && b.environment) {
            const auto it = options.target_tasks.find({*b.study, *b.environment});
            b.target_task = it == options.target_tasks.end() ? std::nullopt : std::optional<std::string>(it->second);
        }
        if (!q.getColumn(9).isNull()) {
            b.clock_offset_ms = q.getColumn(9).getDouble();
        }
        b.created_us = q.getColumn(10).getInt64();
        b.ended_us = optional_int(q.getColumn(11));
        b.stop_reason = optional_text(q.getColumn(12));
        b.passed = optional_int(q.getColumn(13));
        const bool same_participant = !blocks.empty() && blocks.back().participant_id == b.participant_id;
        if (!same_participant) {
            b.block_number = 1;
        } else {
            b.block_number = blocks.back().block_number + (blocks.back().phase_index == b.phase_index ? 0 : 1);
        }
        blocks.push_back(std::move(b));
    }
    return blocks;
}

} // namespace clicker::exporting
