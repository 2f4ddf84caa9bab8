#include "server/researcher/plot_data.hpp"

#include "server/export/csv.hpp"
#include "server/export/study_export.hpp"
#include "server/metrics/strategy_estimate.hpp"

#include <SQLiteCpp/Database.h>
#include <SQLiteCpp/Statement.h>

#include <array>
#include <charconv>
#include <tuple>
#include <functional>
#include <map>
#include <set>
#include <sstream>

namespace clicker::researcher {

namespace {

// Every object in the phase tree (sequences nest phases) and the blocks they hold.
void walk(const nlohmann::json& node, const std::function<void(const nlohmann::json&)>& visit)
{
    if (node.is_object()) {
        visit(node);
        for (const auto& [key, value] : node.items()) {
            walk(value, visit);
        }
    } else if (node.is_array()) {
        for (const auto& value : node) {
            walk(value, visit);
        }
    }
}

std::string string_at(const nlohmann::json& object, const char* key)
{
    const auto it = object.find(key);
    return it != object.end() && it->is_string() ? it->get<std::string>() : std::string();
}

nlohmann::json typed_cell(const exporting::ParsedField& field, exporting::ColumnType type)
{
    using exporting::ColumnType;
    if (field.text.empty() && !field.quoted) {
        return nullptr;
    }
    if (type == ColumnType::integer || type == ColumnType::boolean) {
        std::int64_t v = 0;
        const auto [end, ec] = std::from_chars(field.text.data(), field.text.data() + field.text.size(), v);
        if (ec == std::errc{} && end == field.text.data() + field.text.size()) {
            return v;
        }
    } else if (type == ColumnType::real) {
        double v = 0.0;
        const auto [end, ec] = std::from_chars(field.text.data(), field.text.data() + field.text.size(), v);
        if (ec == std::errc{} && end == field.text.data() + field.text.size()) {
            return v;
        }
    }
    return field.text;
}

// The Likert items of the served study, in order, with their point labels.
std::vector<std::pair<std::string, nlohmann::json>> likert_items(const study::Study& served)
{
    std::vector<std::pair<std::string, nlohmann::json>> items;
    std::set<std::string> seen;
    walk(served.phases, [&](const nlohmann::json& o) {
        if (string_at(o, "type") != "likert" || string_at(o, "id").empty() || !seen.insert(string_at(o, "id")).second) {
            return;
        }
        nlohmann::json points = nlohmann::json::array();
        const std::string scale = string_at(o, "scale");
        if (!scale.empty() && served.scales.contains(scale)) {
            points = served.scales[scale];
        } else if (o.contains("points") && o["points"].is_array()) {
            points = o["points"];
        }
        items.emplace_back(string_at(o, "id"), points);
    });
    return items;
}

} // namespace

std::vector<std::string> plot_kinds(const study::Study& study)
{
    bool speed = false, strategy = false, assignment = false, likert = false;
    const auto learner_kind = [&](const std::string& learner) {
        speed = speed || learner == "goal_sabl";
        strategy = strategy || learner == "contextual_sabl" || learner == "isabl" || learner == "m0" || learner == "m+0";
        assignment = assignment || learner == "q_sfra" || learner == "q_sfaa";
    };
    walk(study.phases, [&](const nlohmann::json& o) {
        // An attention check is not a questionnaire answer (likert_distributions leaves them out too),
        // so a study whose only Likert items are checks (need-for-speed) gets no questionnaire section.
        if (string_at(o, "type") == "likert" && !o.contains("attention_check")) {
            likert = true;
        }
        const auto block = o.find("block");
        if (block == o.end() || !block->is_object()) {
            return;
        }
        if (block->contains("learner") && (*block)["learner"].is_object()) {
            learner_kind(string_at((*block)["learner"], "type"));
        }
        const std::string domain = string_at(*block, "domain");
        assignment = assignment || domain == "sokoban" || string_at(*block, "input") == "action";
    });
    // A block's learner may come from the design ("learner": "$agent.learner",
    // learning-from-nothing's four learners): every learner a level names counts.
    const auto levels = [&](const std::vector<study::Level>& ls) {
        for (const auto& level : ls) {
            walk(level.values, [&](const nlohmann::json& o) {
                const auto learner = o.find("learner");
                if (learner != o.end() && learner->is_object()) {
                    learner_kind(string_at(*learner, "type"));
                }
            });
        }
    };
    for (const auto& f : study.design.between) {
        levels(f.levels);
    }
    for (const auto& w : study.design.within) {
        levels(w.items);
    }
    std::vector<std::string> kinds;
    for (const auto& [on, name] : {std::pair{speed, "speed"}, std::pair{strategy, "strategy"},
                                   std::pair{assignment, "assignment"}, std::pair{likert, "likert"}}) {
        if (on) {
            kinds.emplace_back(name);
        }
    }
    return kinds;
}

nlohmann::json export_table(SQLite::Database& db, const exporting::ExportFile& file,
                            const exporting::ExportOptions& options)
{
    std::ostringstream csv;
    exporting::write_export_file(db, file, options, csv);
    std::vector<std::vector<exporting::ParsedField>> parsed;
    if (!exporting::parse_csv_fields(csv.str(), parsed) || parsed.empty()) {
        throw std::runtime_error(file.name + " could not be read back");
    }
    std::map<std::string, const exporting::ColumnSpec*> specs;
    const std::vector<exporting::ColumnSpec> column_specs = file.columns(db, options);
    for (const auto& c : column_specs) {
        specs[c.name] = &c;
    }
    nlohmann::json columns = nlohmann::json::array();
    std::vector<exporting::ColumnType> types;
    for (const auto& header : parsed.front()) {
        const auto it = specs.find(header.text);
        const auto type = it == specs.end() ? exporting::ColumnType::text : it->second->type;
        types.push_back(type);
        columns.push_back({{"name", header.text},
                           {"type", exporting::type_name(type)},
                           {"unit", it == specs.end() ? "" : it->second->unit}});
    }
    nlohmann::json rows = nlohmann::json::array();
    for (std::size_t r = 1; r < parsed.size(); ++r) {
        nlohmann::json row = nlohmann::json::array();
        for (std::size_t i = 0; i < types.size(); ++i) {
            row.push_back(i < parsed[r].size() ? typed_cell(parsed[r][i], types[i]) : nlohmann::json(nullptr));
        }
        rows.push_back(std::move(row));
    }
    return {{"file", file.name}, {"columns", std::move(columns)}, {"rows", std::move(rows)}};
}

nlohmann::json likert_distributions(SQLite::Database& db, const study::Study& served, const std::string& study_name)
{
    nlohmann::json out = nlohmann::json::array();
    if (!db.tableExists("survey_responses")) {
        return out;
    }
    // item -> condition -> value -> count, and the wording shown.
    std::map<std::string, std::map<std::string, std::map<std::string, std::int64_t>>> counts;
    std::map<std::string, std::string> wording;
    std::vector<std::string> order;
    SQLite::Statement q(db, "SELECT r.item_id, COALESCE(p.cell_label, ''), r.value, MAX(r.wording), COUNT(*) "
                            "FROM survey_responses r JOIN participants p USING (participant_id) "
                            "WHERE r.item_type = 'likert' AND r.attention_check = 0 AND r.value IS NOT NULL "
                            "AND p.study = ? AND p.preview_cell IS NULL GROUP BY r.item_id, p.cell_label, r.value");
    q.bind(1, study_name);
    while (q.executeStep()) {
        const std::string item = q.getColumn(0).getString();
        const auto value = nlohmann::json::parse(q.getColumn(2).getString(), nullptr, false);
        const std::string point = value.is_string() ? value.get<std::string>() : value.dump();
        if (!counts.count(item)) {
            order.push_back(item);
        }
        counts[item][q.getColumn(1).getString()][point] += q.getColumn(4).getInt64();
        wording[item] = q.getColumn(3).getString();
    }
    std::vector<std::pair<std::string, nlohmann::json>> items;
    if (study_name == served.name) {
        items = likert_items(served);
    }
    for (const auto& item : order) {
        bool known = false;
        for (const auto& [id, points] : items) {
            known = known || id == item;
        }
        if (!known) {
            items.emplace_back(item, nlohmann::json::array());
        }
    }
    for (const auto& [item, labels] : items) {
        const auto found = counts.find(item);
        if (found == counts.end()) {
            continue; // nobody answered it yet, or it is an attention check
        }
        // Points are "1".."n"; without the labels, as many as the largest answer.
        std::size_t n = labels.size();
        for (const auto& [condition, by_value] : found->second) {
            for (const auto& [point, count] : by_value) {
                std::size_t k = 0;
                std::from_chars(point.data(), point.data() + point.size(), k);
                n = std::max(n, k);
            }
        }
        nlohmann::json per_condition = nlohmann::json::object();
        for (const auto& [condition, by_value] : found->second) {
            nlohmann::json row = nlohmann::json::array();
            for (std::size_t k = 1; k <= n; ++k) {
                const auto it = by_value.find(std::to_string(k));
                row.push_back(it == by_value.end() ? 0 : it->second);
            }
            per_condition[condition.empty() ? "unassigned" : condition] = std::move(row);
        }
        nlohmann::json points = labels;
        for (std::size_t k = points.size(); k < n; ++k) {
            points.push_back(std::to_string(k + 1));
        }
        out.push_back({{"item", item}, {"wording", wording[item]}, {"points", points}, {"counts", per_condition}});
    }
    return out;
}

nlohmann::json strategy_switches(SQLite::Database& db, const std::string& study_name)
{
    nlohmann::json out = nlohmann::json::array();
    if (!db.tableExists("training_steps") || !db.tableExists("participants")) {
        return out;
    }
    std::map<std::tuple<std::string, std::string, std::string>, std::int64_t> counts;
    const auto close_block = [&](const std::string& condition, const std::vector<metrics::JudgedStep>& steps) {
        if (steps.empty()) {
            return;
        }
        const metrics::StrategySwitch sw = metrics::strategy_switch(steps);
        if (!sw.begin.strategy.empty() && !sw.end.strategy.empty()) {
            ++counts[{condition, sw.begin.strategy, sw.end.strategy}];
        }
    };
    // The blocks first, then each block's steps by its primary key in step
    // order: no sort of every step of the study.
    std::vector<std::pair<std::string, std::string>> blocks; // session, condition
    {
        SQLite::Statement q(db, "SELECT t.session_id, COALESCE(p.cell_label, '') FROM training_sessions t "
                                "JOIN participants p USING (participant_id) "
                                "WHERE p.study = ? AND p.preview_cell IS NULL AND t.phase_type = 'training' ORDER BY t.session_id");
        q.bind(1, study_name);
        while (q.executeStep()) {
            blocks.emplace_back(q.getColumn(0).getString(), q.getColumn(1).getString());
        }
    }
    SQLite::Statement q(db, "SELECT optimal, credited_value FROM training_steps "
                            "WHERE session_id = ? AND optimal IS NOT NULL ORDER BY step_index");
    std::vector<metrics::JudgedStep> steps;
    for (const auto& [session, condition] : blocks) {
        q.reset();
        q.bind(1, session);
        steps.clear();
        while (q.executeStep()) {
            steps.push_back(metrics::JudgedStep{q.getColumn(0).getInt() == 1, q.getColumn(1).getInt()});
        }
        close_block(condition, steps);
    }
    for (const auto& [key, n] : counts) {
        out.push_back({{"condition", std::get<0>(key)}, {"begin", std::get<1>(key)}, {"end", std::get<2>(key)}, {"blocks", n}});
    }
    return out;
}

nlohmann::json assignment_counts(SQLite::Database& db, const std::string& study_name)
{
    nlohmann::json out = nlohmann::json::array();
    if (!db.tableExists("training_suggestions") || !db.tableExists("participants")) {
        return out;
    }
    // One row per block first (each subquery reads one session's rows by
    // its primary key; steps are numbered from 0 without gaps, so the last
    // index gives their count from one seek), then summed per condition and method.
    SQLite::Statement q(
        db, "SELECT COALESCE(p.cell_label, ''), COALESCE(json_extract(t.block, '$.learner.type'), ''), "
            "  COALESCE((SELECT MAX(step_index) + 1 FROM training_steps s WHERE s.session_id = t.session_id), 0), "
            "  (SELECT COUNT(*) FROM training_feedback f WHERE f.session_id = t.session_id) + "
            "  (SELECT COUNT(*) FROM training_suggestions g WHERE g.session_id = t.session_id), "
            "  (SELECT COUNT(*) FROM training_feedback f WHERE f.session_id = t.session_id AND f.correct = 1) + "
            "  (SELECT COUNT(*) FROM training_suggestions g WHERE g.session_id = t.session_id AND g.correct = 1), "
            "  (SELECT COUNT(*) FROM training_feedback f WHERE f.session_id = t.session_id AND f.correct = 0) + "
            "  (SELECT COUNT(*) FROM training_suggestions g WHERE g.session_id = t.session_id AND g.correct = 0) "
            "FROM training_sessions t JOIN participants p USING (participant_id) "
            "WHERE p.study = ? AND p.preview_cell IS NULL AND t.phase_type = 'training'");
    q.bind(1, study_name);
    std::map<std::pair<std::string, std::string>, std::array<std::int64_t, 4>> sums;
    while (q.executeStep()) {
        auto& row = sums[{q.getColumn(0).getString(), q.getColumn(1).getString()}];
        for (int i = 0; i < 4; ++i) {
            row[static_cast<std::size_t>(i)] += q.getColumn(2 + i).getInt64();
        }
    }
    for (const auto& [key, v] : sums) {
        out.push_back({{"condition", key.first.empty() ? "unassigned" : key.first},
                       {"method", key.second},
                       {"steps", v[0]},
                       {"feedback", v[1]},
                       {"correct", v[2]},
                       {"wrong", v[3]}});
    }
    return out;
}

} // namespace clicker::researcher
