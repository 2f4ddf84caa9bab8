#include "server/simulate/learner_table.hpp"

#include "server/simulate/fixed_number.hpp"
#include "server/storage/database.hpp"

#include <SQLiteCpp/Database.h>
#include <SQLiteCpp/Statement.h>

#include <map>
#include <sstream>
#include <utility>

namespace clicker::simulate {

namespace {

// The blocks the table covers, with their domain and learner: a subquery to select FROM.
constexpr const char* blocks_sql =
    "(SELECT session_id, summary, json_extract(block, '$.domain') AS d, json_extract(block, '$.learner.type') AS l "
    "FROM training_sessions WHERE phase_type = 'training' AND ended_us IS NOT NULL AND stop_reason <> 'abandoned' "
    "AND json_extract(block, '$.domain') IN ('chase', 'sokoban')) s";

std::optional<double> optional_double(const SQLite::Column& c)
{
    return c.isNull() ? std::nullopt : std::optional(c.getDouble());
}

} // namespace

std::vector<LearnerRow> learner_table(const std::filesystem::path& db_file)
{
    const auto db = storage::open_database(db_file, storage::Access::read_only);
    using Key = std::pair<std::string, std::string>;
    SQLite::Statement blocks(*db, std::string("SELECT d, l, COUNT(*), AVG(json_extract(summary, '$.steps')), "
                                              "AVG(json_extract(summary, '$.accuracy')), "
                                              "AVG(json_extract(summary, '$.wins')), AVG(json_extract(summary, '$.losses')), "
                                              "AVG(json_extract(summary, '$.presses')) FROM ") +
                                      blocks_sql + " GROUP BY d, l ORDER BY d, l");
    std::vector<LearnerRow> out;
    std::map<Key, std::size_t> index;
    while (blocks.executeStep()) {
        LearnerRow r;
        r.domain = blocks.getColumn(0).getString();
        r.learner = blocks.getColumn(1).getString();
        r.blocks = blocks.getColumn(2).getInt();
        r.mean_steps = blocks.getColumn(3).getDouble();
        r.mean_accuracy = optional_double(blocks.getColumn(4));
        r.mean_wins = optional_double(blocks.getColumn(5));
        r.mean_losses = optional_double(blocks.getColumn(6));
        r.mean_inputs = blocks.getColumn(7).getDouble();
        index[{r.domain, r.learner}] = out.size();
        out.push_back(std::move(r));
    }
    // Presses and suggestions are scored in their own tables (NULL: not scoreable, left out by AVG).
    SQLite::Statement correct(*db, std::string("SELECT s.d, s.l, AVG(i.correct) FROM ") + blocks_sql +
                                       " JOIN (SELECT session_id, correct FROM training_feedback UNION ALL "
                                       "SELECT session_id, correct FROM training_suggestions) i "
                                       "ON i.session_id = s.session_id GROUP BY s.d, s.l");
    while (correct.executeStep()) {
        const auto it = index.find({correct.getColumn(0).getString(), correct.getColumn(1).getString()});
        if (it != index.end()) {
            out[it->second].correct_share = optional_double(correct.getColumn(2));
        }
    }
    return out;
}

std::string format_learner_table(const std::vector<LearnerRow>& rows)
{
    std::ostringstream o;
    o << "| domain | learner | blocks | steps | final accuracy | wins | losses | inputs | correct inputs |\n"
         "|---|---|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const auto& r : rows) {
        o << "| " << r.domain << " | " << r.learner << " | " << r.blocks << " | " << fixed_number(r.mean_steps, 1) << " | "
          << (r.mean_accuracy ? fixed_number(100.0 * *r.mean_accuracy, 1) + "%" : std::string("-")) << " | "
          << fixed_number(r.mean_wins, 2) << " | " << fixed_number(r.mean_losses, 2) << " | " << fixed_number(r.mean_inputs, 1) << " | "
          << (r.correct_share ? fixed_number(100.0 * *r.correct_share, 1) + "%" : std::string("-")) << " |\n";
    }
    return o.str();
}

} // namespace clicker::simulate
