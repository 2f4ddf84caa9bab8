#include "server/withdrawal/panel_id_unlinking.hpp"

#include <SQLiteCpp/Database.h>
#include <SQLiteCpp/Statement.h>

namespace clicker::withdrawal {

namespace {

// The participations of the request: ?1 study, ?2 the cut-off or NULL.
constexpr const char* listed = " FROM external_ids x JOIN participants p ON p.participant_id = x.participant_id "
                               " WHERE x.study = ?1 AND (?2 IS NULL OR p.created_us < ?2)";

void bind_request(SQLite::Statement& q, const UnlinkRequest& r)
{
    q.bind(1, r.study);
    if (r.before_us) {
        q.bind(2, static_cast<int64_t>(*r.before_us));
    } else {
        q.bind(2);
    }
}

} // namespace

UnlinkReport unlink_panel_ids(SQLite::Database& db, const UnlinkRequest& request, std::int64_t now_us)
{
    UnlinkReport report;
    if (!db.tableExists("external_ids")) {
        return report;
    }
    SQLite::Statement unfinished(db, std::string("SELECT COUNT(*)") + listed + " AND p.status IN ('started', 'active')");
    bind_request(unfinished, request);
    unfinished.executeStep();
    report.unfinished = static_cast<std::size_t>(unfinished.getColumn(0).getInt64());
    if (report.unfinished > 0 && !request.force) {
        report.refused = true;
        return report;
    }
    SQLite::Statement ids(db, std::string("SELECT x.participant_id") + listed);
    bind_request(ids, request);
    while (ids.executeStep()) {
        report.participant_ids.push_back(ids.getColumn(0).getString());
    }
    SQLite::Statement del(db, "DELETE FROM external_ids WHERE study = ?1 AND participant_id IN "
                              "(SELECT participant_id FROM participants WHERE ?2 IS NULL OR created_us < ?2)");
    bind_request(del, request);
    report.removed = static_cast<std::size_t>(del.exec());
    SQLite::Statement note(db, "INSERT INTO id_unlinks (study, unlinked_us, before_us, removed, forced, unlinked_by) "
                               "VALUES (?, ?, ?, ?, ?, ?)");
    note.bind(1, request.study);
    note.bind(2, static_cast<int64_t>(now_us));
    if (request.before_us) {
        note.bind(3, static_cast<int64_t>(*request.before_us));
    } else {
        note.bind(3);
    }
    note.bind(4, static_cast<int64_t>(report.removed));
    note.bind(5, request.force ? 1 : 0);
    note.bind(6, request.unlinked_by);
    note.exec();
    return report;
}

} // namespace clicker::withdrawal
