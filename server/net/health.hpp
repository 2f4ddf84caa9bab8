#pragma once
// GET /healthz: whether this server can store what it is given, with the
// figures an operator watches (connections, the writer's queue, live
// sessions, step lateness). 503 while the database writer is failing.

#include "server/http/route_table.hpp"

namespace clicker::net {

struct ServerContext;

// `context` must outlive the route table.
void add_health_route(web::RouteTable& routes, const ServerContext& context);

} // namespace clicker::net
