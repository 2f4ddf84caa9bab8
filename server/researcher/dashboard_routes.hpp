#pragma once
// The dashboard's API, every route behind the researcher session:
//   GET  /api/researcher/dashboard            -> dashboard_snapshot (dashboard_query.hpp)
//   GET  /api/researcher/plots[?study=NAME]   -> {"study","kinds","blocks": export_table of blocks.csv,
//                                                 "likert", "switches", "assignment"} (plot_data.hpp)
//   GET  /api/researcher/participants[?study=NAME&status=S] -> the participant list with panel ids and
//                                                 Prolific's bulk lists (participant_list.hpp)
//   GET  /api/researcher/exports              -> {"files": [{"name","description"}]} every export file
//   POST /api/researcher/export-jobs          {"file", "study"?} (CSRF) -> 202 {"id", ...status}
//   GET  /api/researcher/export-jobs/<id>     -> the job's status (export_jobs.hpp)
//   GET  /api/researcher/export-jobs/<id>/file -> the finished CSV (once)
// Everything that reads the database runs on the area's pool on a
// read-only connection.

#include "server/researcher/route_helpers.hpp"

namespace clicker::researcher {

void add_dashboard_routes(web::RouteTable& routes, const Area& area);

} // namespace clicker::researcher
