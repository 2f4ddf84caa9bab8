#pragma once
// The practice phases' HTTP API (docs/PARTICIPANT_API.md, "Practice phases"),
// with the participant cookie:
//   GET  /api/practice          the current practice phase: map, state, progress, wording
//   POST /api/practice/move     practice_control: one move; answered after the commit
//   POST /api/practice/answer   practice_feedback: one answer; answered after the commit

#include "server/http/route_table.hpp"
#include "server/practice/practice_service.hpp"

namespace clicker::flow {
class TrainingGateway;
}
namespace clicker::storage {
class Writer;
}
namespace clicker::study {
struct Study;
}

namespace clicker::practice {

// The routes own the practice service; gateway, writer and study must
// outlive them (clicker serve stops the writer before they go). `clock`
// stamps the rows and paces the rate limit (default: the system clock;
// clicker simulate passes its virtual one).
void add_practice_routes(web::RouteTable& routes, flow::TrainingGateway& gateway, storage::Writer& writer,
                         const study::Study& study, PracticeService::Clock clock = {});

} // namespace clicker::practice
