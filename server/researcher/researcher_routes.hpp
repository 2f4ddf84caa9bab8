#pragma once
// Registers the researcher area into the route table:
//   POST /api/researcher/sign-in    {"name","password"} -> cookie + {"researcher","csrf_token"}
//   POST /api/researcher/sign-out   (CSRF)
//   GET  /api/researcher/session    -> {"researcher","csrf_token"}
//   the dashboard's API (dashboard_routes.hpp: snapshot, plots, export jobs)
//   GET  /api/researcher/export/<file>.csv[?study=NAME] -> a CSV download
//   POST /api/researcher/withdraw, /unlink-ids (withdrawal_routes.hpp)
//   POST /api/researcher/preview    {"cell"} -> a preview participant's cookie (preview_routes.hpp)
//   GET  /researcher/...            the area's pages (sign-in page public)
//   GET  /vendor/...                the plotting library (public, no data)
// Every route but sign-in, the sign-in page and /vendor/ answers 401 without
// a valid session; state-changing routes answer 403 without the CSRF token.

#include "server/http/route_table.hpp"
#include "server/researcher/preview_routes.hpp"
#include "server/researcher/withdrawal_routes.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <functional>
#include <memory>

namespace clicker::storage {
class Writer;
}
namespace clicker::study {
struct Study;
}

namespace clicker::researcher {

// What the area works with; everything must outlive the routes.
struct ResearcherSetup {
    std::filesystem::path db_file;
    std::filesystem::path web_root; // canonical
    const study::Study* study = nullptr;
    storage::Writer* writer = nullptr;
    std::function<nlohmann::json()> health_report; // GET /api/researcher/health (net/health.hpp)
    std::string cookie_path = "/";                 // the server's path prefix (serve --path-prefix)
    ParticipantRights rights;                      // withdrawal and unlinking (withdrawal_routes.hpp)
    StartPreview start_preview;                    // POST /api/researcher/preview (preview_routes.hpp)
};

struct ResearcherArea;

// Loads the sign-in sessions still active from the database (when its schema
// has the researcher tables) and adds the routes. Call before listening.
// Returns the area the routes share, so the server can stop its pool at
// shutdown: work on the pool holds the area too, and the pool must not be
// destroyed by its own last task.
std::shared_ptr<ResearcherArea> add_researcher_routes(web::RouteTable& routes, const ResearcherSetup& setup);

// Waits for the area's pool to finish its work (call after the I/O threads stopped).
void stop_researcher_area(ResearcherArea& area);

} // namespace clicker::researcher
