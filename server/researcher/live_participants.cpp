#include "server/researcher/live_participants.hpp"

#include "server/study/flow_resolver.hpp"

#include <SQLiteCpp/Database.h>
#include <SQLiteCpp/Statement.h>

#include <algorithm>
#include <vector>

namespace clicker::researcher {

namespace {

struct Candidate {
    std::string participant_id;
    std::string study;
    std::string condition;
    int cell = -1;
    std::uint64_t seed = 0;
    int phase_index = 0;
    std::int64_t last_active_us = 0;
    std::string session_id; // the open block, if any
    std::string block_type;
    nlohmann::json block;
    bool preview = false; // a researcher's preview (migration 0013)
};

nlohmann::json phase_of(const Candidate& c, const study::Study& served)
{
    nlohmann::json phase{{"index", c.phase_index}, {"type", nullptr}, {"id", nullptr}};
    if (c.study != served.name || c.cell < 0 || c.cell >= static_cast<int>(served.cells.size())) {
        return phase;
    }
    std::vector<study::StudyError> errors;
    const auto flow = study::resolve_flow(served, served.cells[static_cast<std::size_t>(c.cell)], c.seed, errors);
    if (c.phase_index >= 0 && c.phase_index < static_cast<int>(flow.phases.size())) {
        phase["type"] = flow.phases[static_cast<std::size_t>(c.phase_index)].type;
        phase["id"] = flow.phases[static_cast<std::size_t>(c.phase_index)].id;
    }
    return phase;
}

// Steps, last step, lateness and connection quality of one open block.
nlohmann::json block_of(SQLite::Database& db, const Candidate& c, std::int64_t& last_seen_us)
{
    nlohmann::json out{{"type", c.block_type},
                       {"environment", c.block.value("environment", "")},
                       {"steps", 0},
                       {"last_step_us", nullptr},
                       {"rtt_ms", nullptr},
                       {"clock_offset_spread_ms", nullptr},
                       {"lateness_mean_ms", nullptr},
                       {"lateness_max_ms", nullptr}};
    {
        SQLite::Statement q(db, "SELECT MAX(step_index), MAX(sent_us) FROM training_steps WHERE session_id = ?");
        q.bind(1, c.session_id);
        if (q.executeStep() && !q.getColumn(0).isNull()) {
            out["steps"] = q.getColumn(0).getInt64() + 1;
            out["last_step_us"] = q.getColumn(1).getInt64();
        }
    }
    {
        // The page drew a step: the participant is there.
        SQLite::Statement q(db, "SELECT MAX(received_us) FROM training_renders WHERE session_id = ?");
        q.bind(1, c.session_id);
        if (q.executeStep() && !q.getColumn(0).isNull()) {
            last_seen_us = std::max(last_seen_us, q.getColumn(0).getInt64());
        }
    }
    {
        SQLite::Statement q(db, "SELECT rtt_us, offset_ms, received_us FROM training_clock_samples WHERE session_id = ? "
                                "ORDER BY ping_id DESC LIMIT ?");
        q.bind(1, c.session_id);
        q.bind(2, recent_clock_samples);
        std::vector<double> rtts;
        std::vector<double> offsets;
        while (q.executeStep()) {
            rtts.push_back(static_cast<double>(q.getColumn(0).getInt64()) / 1000.0);
            offsets.push_back(q.getColumn(1).getDouble());
            last_seen_us = std::max(last_seen_us, q.getColumn(2).getInt64());
        }
        // The offset itself is arbitrary (performance.now() counts from the
        // page's load); how much it moves between pings says whether the
        // page's clock, and so its press times, can be trusted.
        if (offsets.size() >= 2) {
            const auto [lo, hi] = std::minmax_element(offsets.begin(), offsets.end());
            out["clock_offset_spread_ms"] = *hi - *lo;
        }
        if (!rtts.empty()) {
            // The median: one slow ping does not make a connection look bad.
            std::sort(rtts.begin(), rtts.end());
            const std::size_t n = rtts.size();
            out["rtt_ms"] = n % 2 == 1 ? rtts[n / 2] : (rtts[n / 2 - 1] + rtts[n / 2]) / 2.0;
        }
    }
    {
        SQLite::Statement q(db, "SELECT sent_us - scheduled_us FROM training_steps WHERE session_id = ? "
                                "ORDER BY step_index DESC LIMIT ?");
        q.bind(1, c.session_id);
        q.bind(2, recent_steps);
        double sum = 0.0;
        std::int64_t max_us = 0;
        int n = 0;
        while (q.executeStep()) {
            const std::int64_t late = q.getColumn(0).getInt64();
            sum += static_cast<double>(late);
            max_us = n == 0 ? late : std::max(max_us, late);
            ++n;
        }
        if (n > 0) {
            out["lateness_mean_ms"] = sum / n / 1000.0;
            out["lateness_max_ms"] = static_cast<double>(max_us) / 1000.0;
        }
    }
    return out;
}

} // namespace

nlohmann::json live_participants(SQLite::Database& db, const study::Study& served, std::int64_t now_us)
{
    nlohmann::json out = nlohmann::json::array();
    if (!db.tableExists("participants")) {
        return out;
    }
    const bool training = db.tableExists("training_sessions");
    const std::string open_block =
        training ? "LEFT JOIN training_sessions t ON t.participant_id = p.participant_id AND t.phase_index = "
                   "p.current_phase AND t.ended_us IS NULL "
                 : "";
    SQLite::Statement q(db, "SELECT p.participant_id, p.study, p.cell_label, p.cell, p.seed, p.current_phase, "
                            "p.last_active_us, p.preview_cell IS NOT NULL, " +
                                std::string(training ? "t.session_id, t.phase_type, t.block " : "NULL, NULL, NULL ") +
                                "FROM participants p " + open_block +
                                "WHERE p.status IN ('started', 'active') ORDER BY p.created_us");
    std::vector<Candidate> candidates;
    while (q.executeStep()) {
        Candidate c;
        c.participant_id = q.getColumn(0).getString();
        c.study = q.getColumn(1).getString();
        c.condition = q.getColumn(2).isNull() ? "" : q.getColumn(2).getString();
        c.cell = q.getColumn(3).isNull() ? -1 : q.getColumn(3).getInt();
        c.seed = static_cast<std::uint64_t>(q.getColumn(4).getInt64());
        c.phase_index = q.getColumn(5).getInt();
        c.last_active_us = q.getColumn(6).getInt64();
        c.preview = q.getColumn(7).getInt() != 0;
        if (!q.getColumn(8).isNull()) {
            c.session_id = q.getColumn(8).getString();
            c.block_type = q.getColumn(9).getString();
            c.block = nlohmann::json::parse(q.getColumn(10).getString(), nullptr, false);
            if (!c.block.is_object()) {
                c.block = nlohmann::json::object();
            }
        }
        candidates.push_back(std::move(c));
    }
    for (const Candidate& c : candidates) {
        std::int64_t last_seen = c.last_active_us;
        nlohmann::json block = nullptr;
        if (!c.session_id.empty()) {
            block = block_of(db, c, last_seen);
        }
        if (last_seen < now_us - live_window_us) {
            continue;
        }
        out.push_back({{"participant", c.participant_id.substr(0, 8)},
                       {"study", c.study},
                       {"condition", c.condition},
                       {"preview", c.preview},
                       {"phase", phase_of(c, served)},
                       {"block", std::move(block)},
                       {"last_seen_us", last_seen}});
    }
    return out;
}

} // namespace clicker::researcher
