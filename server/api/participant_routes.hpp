#pragma once
// The participant HTTP API (docs/PARTICIPANT_API.md):
//   POST /api/participants     start or resume; body {"query": "<landing query string>"}; sets the cookie
//   GET  /api/flow             the current phase, resolved, with its wording
//   POST /api/phases/<index>   submit that phase's result; answered after the commit

#include "server/http/route_table.hpp"

#include <string>

namespace clicker::flow {
class FlowEngine;
}
namespace clicker::study {
struct Study;
}

namespace clicker::api {

// `engine` and `study` (the served study) must outlive the routes;
// `cookie_path` scopes the participant cookie (serve --path-prefix, else "/").
void add_participant_routes(web::RouteTable& routes, flow::FlowEngine& engine, const study::Study& study,
                            const std::string& cookie_path);

} // namespace clicker::api
