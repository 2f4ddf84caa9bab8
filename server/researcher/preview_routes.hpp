#pragma once
// POST /api/researcher/preview {"cell": N} (CSRF): a preview participant of
// that cell (FlowEngine::start_preview). The answer sets the participant
// cookie in the researcher's browser, so the participant pages ("../")
// open as that preview participant: the real pages and training, flagged
// preview, never counted in balancing, left out of exports unless asked for.

#include "server/flow/flow_engine.hpp"
#include "server/http/route_table.hpp"

#include <functional>
#include <memory>

namespace clicker::researcher {

struct ResearcherArea;

using StartPreview = std::function<void(int cell, flow::ReplyFn reply)>;

void add_preview_route(web::RouteTable& routes, const std::shared_ptr<ResearcherArea>& area, StartPreview start);

} // namespace clicker::researcher
