#pragma once
// Registers the researcher area into the route table:
//   POST /api/researcher/sign-in    {"name","password"} -> cookie + {"researcher","csrf_token"}
//   POST /api/researcher/sign-out   (CSRF)
//   GET  /api/researcher/session    -> {"researcher","csrf_token"}
//   the dashboard's API (dashboard_routes.hpp: snapshot, plots, export jobs)
//   GET  /api/researcher/export/<file>.csv[?study=NAME] -> a CSV download
//   GET  /researcher/...            the area's pages (sign-in page public)
//   GET  /vendor/...                the plotting library (public, no data)
// Every route but sign-in, the sign-in page and /vendor/ answers 401 without
// a valid session; state-changing routes answer 403 without the CSRF token.

namespace clicker::net {
struct ServerContext;
}

namespace clicker::researcher {

// Loads the sign-in sessions still active from the database (when its schema
// has the researcher tables) and adds the routes. Call before listening.
void add_researcher_routes(net::ServerContext& context);

} // namespace clicker::researcher
