#include "server/researcher/dashboard_query.hpp"

#include "server/researcher/live_participants.hpp"
#include "server/researcher/plot_data.hpp"
#include "server/researcher/study_overview.hpp"

#include <SQLiteCpp/Database.h>
#include <SQLiteCpp/Transaction.h>

namespace clicker::researcher {

nlohmann::json dashboard_snapshot(SQLite::Database& db, const study::Study& served, std::int64_t now_us)
{
    SQLite::Transaction snapshot(db, SQLite::TransactionBehavior::DEFERRED);
    nlohmann::json out{{"generated_us", now_us},
                       {"schema_version", db.execAndGet("PRAGMA user_version").getInt()},
                       {"served", served.name},
                       {"plots", plot_kinds(served)},
                       {"studies", nlohmann::json::array()},
                       {"live", nlohmann::json::array()}};
    if (db.tableExists("participants") && db.tableExists("consents")) {
        out["studies"] = study_overviews(db, served);
        out["live"] = live_participants(db, served, now_us);
    }
    return out;
}

} // namespace clicker::researcher
