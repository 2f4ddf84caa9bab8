#include "server/researcher/participant_list.hpp"

#include <SQLiteCpp/Database.h>
#include <SQLiteCpp/Statement.h>
#include <SQLiteCpp/Transaction.h>

namespace clicker::researcher {

namespace {

using nlohmann::json;

json text_or_null(const SQLite::Column& c) { return c.isNull() ? json(nullptr) : json(c.getString()); }

// Prolific ids by the list each state belongs on.
json bulk_lists(SQLite::Database& db, const std::string& study)
{
    json lists{{"approve", json::array()}, {"screened_out", json::array()}, {"return", json::array()}};
    SQLite::Statement q(db, "SELECT x.external_id, p.status FROM external_ids x "
                            "JOIN participants p ON p.participant_id = x.participant_id "
                            "WHERE x.study = ? AND x.source = 'prolific' ORDER BY x.external_id");
    q.bind(1, study);
    while (q.executeStep()) {
        const std::string status = q.getColumn(1).getString();
        const char* list = status == "completed"      ? "approve"
                           : status == "screened_out" ? "screened_out"
                           : (status == "declined" || status == "abandoned" || status == "excluded") ? "return"
                                                                                                     : nullptr;
        if (list != nullptr) {
            lists[list].push_back(q.getColumn(0).getString());
        }
    }
    return lists;
}

} // namespace

json participant_list(SQLite::Database& db, const std::string& study, const std::string& status, std::int64_t now_us)
{
    json out{{"study", study}, {"total", 0}, {"shown", 0}, {"participants", json::array()},
             {"lists", {{"approve", json::array()}, {"screened_out", json::array()}, {"return", json::array()}}}};
    if (!db.tableExists("participants") || !db.tableExists("external_ids")) {
        return out;
    }
    SQLite::Transaction snapshot(db, SQLite::TransactionBehavior::DEFERRED);
    SQLite::Statement total(db, "SELECT COUNT(*) FROM participants WHERE study = ?1 AND (?2 = '' OR status = ?2)");
    total.bind(1, study);
    total.bind(2, status);
    total.executeStep();
    out["total"] = total.getColumn(0).getInt64();

    const bool devices = db.tableExists("participant_devices");
    SQLite::Statement rows(
        db, std::string("SELECT p.participant_id, x.source, x.external_id, p.status, p.cell_label, p.current_phase, "
                        "p.created_us, p.finished_us, p.last_active_us, p.preview_cell, "
                        "(SELECT COUNT(*) FROM survey_responses s WHERE s.participant_id = p.participant_id "
                        "  AND s.attention_check = 1), "
                        "(SELECT COUNT(*) FROM survey_responses s WHERE s.participant_id = p.participant_id "
                        "  AND s.attention_check = 1 AND s.attention_pass = 1), ") +
                (devices ? "(SELECT unmet FROM participant_devices d WHERE d.participant_id = p.participant_id) "
                         : "NULL ") +
                "FROM participants p LEFT JOIN external_ids x ON x.participant_id = p.participant_id "
                "WHERE p.study = ?1 AND (?2 = '' OR p.status = ?2) "
                "ORDER BY p.created_us DESC, p.participant_id LIMIT ?3");
    rows.bind(1, study);
    rows.bind(2, status);
    rows.bind(3, participant_list_limit);
    SQLite::Statement screenings(db, "SELECT kind, passed FROM screenings WHERE participant_id = ? ORDER BY phase_index");
    while (rows.executeStep()) {
        const std::string id = rows.getColumn(0).getString();
        const std::int64_t created = rows.getColumn(6).getInt64();
        const bool finished = !rows.getColumn(7).isNull();
        const std::int64_t until = finished ? rows.getColumn(7).getInt64() : std::max(created, now_us);
        json screened = json::array();
        screenings.reset();
        screenings.bind(1, id);
        while (screenings.executeStep()) {
            screened.push_back({{"kind", screenings.getColumn(0).getString()}, {"passed", screenings.getColumn(1).getInt() == 1}});
        }
        json unmet = rows.getColumn(12).isNull() ? json::array() : json::parse(rows.getColumn(12).getString(), nullptr, false);
        out["participants"].push_back({{"participant_id", id},
                                       {"source", text_or_null(rows.getColumn(1))},
                                       {"external_id", text_or_null(rows.getColumn(2))},
                                       {"status", rows.getColumn(3).getString()},
                                       {"condition", text_or_null(rows.getColumn(4))},
                                       {"preview", !rows.getColumn(9).isNull()},
                                       {"phase", rows.getColumn(5).getInt()},
                                       {"created_us", created},
                                       {"finished_us", finished ? json(rows.getColumn(7).getInt64()) : json(nullptr)},
                                       {"duration_s", static_cast<double>(until - created) / 1e6},
                                       {"attention", {{"asked", rows.getColumn(10).getInt()}, {"passed", rows.getColumn(11).getInt()}}},
                                       {"screenings", screened},
                                       {"requirements_unmet", unmet.is_array() ? unmet : json::array()}});
    }
    out["shown"] = out["participants"].size();
    out["lists"] = bulk_lists(db, study);
    return out;
}

} // namespace clicker::researcher
