#include "server/researcher/dashboard_query.hpp"

#include <SQLiteCpp/Database.h>
#include <SQLiteCpp/Statement.h>
#include <SQLiteCpp/Transaction.h>

namespace clicker::researcher {

namespace {

bool has_table(SQLite::Database& db, const char* name)
{
    SQLite::Statement q(db, "SELECT 1 FROM sqlite_schema WHERE type = 'table' AND name = ?");
    q.bind(1, name);
    return q.executeStep();
}

nlohmann::json studies(SQLite::Database& db)
{
    nlohmann::json out = nlohmann::json::array();
    SQLite::Statement q(db, "SELECT s.study, COUNT(*), "
                            "  (SELECT COUNT(*) FROM steps t JOIN sessions u USING (session_id) WHERE u.study = s.study), "
                            "  (SELECT COUNT(*) FROM feedback f JOIN sessions u USING (session_id) WHERE u.study = s.study) "
                            "FROM sessions s GROUP BY s.study ORDER BY s.study");
    while (q.executeStep()) {
        out.push_back({{"study", q.getColumn(0).getString()},
                       {"sessions", q.getColumn(1).getInt64()},
                       {"steps", q.getColumn(2).getInt64()},
                       {"feedback", q.getColumn(3).getInt64()}});
    }
    return out;
}

nlohmann::json live_sessions(SQLite::Database& db, std::int64_t now_us)
{
    nlohmann::json out = nlohmann::json::array();
    // The last step per session comes from the primary key's order, so this
    // reads one index entry per session, not every step.
    SQLite::Statement q(db, "SELECT s.session_id, s.study, s.environment, s.step_interval_ms, "
                            "  (SELECT MAX(step_index) FROM steps t WHERE t.session_id = s.session_id), "
                            "  (SELECT MAX(sent_us) FROM steps t WHERE t.session_id = s.session_id) AS last_sent, "
                            "  (SELECT COUNT(*) FROM feedback f WHERE f.session_id = s.session_id) "
                            "FROM sessions s WHERE s.created_us > ? - 86400000000 "
                            "AND last_sent > ? ORDER BY s.created_us");
    q.bind(1, static_cast<std::int64_t>(now_us));
    q.bind(2, static_cast<std::int64_t>(now_us - live_window_us));
    while (q.executeStep()) {
        out.push_back({{"session_id", q.getColumn(0).getString()},
                       {"study", q.getColumn(1).getString()},
                       {"environment", q.getColumn(2).getString()},
                       {"step_interval_ms", q.getColumn(3).getInt64()},
                       {"steps", q.getColumn(4).getInt64() + 1},
                       {"last_seen_us", q.getColumn(5).getInt64()},
                       {"feedback", q.getColumn(6).getInt64()}});
    }
    return out;
}

} // namespace

nlohmann::json dashboard_snapshot(SQLite::Database& db, std::int64_t now_us)
{
    SQLite::Transaction snapshot(db, SQLite::TransactionBehavior::DEFERRED);
    nlohmann::json out{{"generated_us", now_us},
                       {"schema_version", db.execAndGet("PRAGMA user_version").getInt()},
                       {"studies", nlohmann::json::array()},
                       {"live", nlohmann::json::array()}};
    if (has_table(db, "sessions") && has_table(db, "steps") && has_table(db, "feedback")) {
        out["studies"] = studies(db);
        out["live"] = live_sessions(db, now_us);
    }
    return out;
}

} // namespace clicker::researcher
