#pragma once
// The researcher's side of the consent form's promises:
//   POST /api/researcher/withdraw    {"participant_id"} or {"external_id", "source"}, "reason" (CSRF)
//        -> 200 {"withdrawn", "study", "rows_deleted"} | 404 | 503
//   POST /api/researcher/unlink-ids  {"study", "before_us", "force"} (CSRF)
//        -> 200 {"removed", "unfinished"} | 409 (unfinished, not forced) | 503
// The work is the flow engine's (FlowEngine::withdraw, unlink_ids), the
// same that clicker admin does offline; the routes parse, check and answer.

#include "server/http/route_table.hpp"
#include "server/withdrawal/withdrawal_request.hpp"

#include <nlohmann/json.hpp>

#include <functional>
#include <memory>
#include <string>

namespace clicker::researcher {

struct ResearcherArea;

struct ParticipantRights {
    using Answer = std::function<void(int status, nlohmann::json body)>;
    std::function<void(withdrawal::WithdrawalRequest, std::string researcher, Answer)> withdraw;
    std::function<void(withdrawal::UnlinkRequest, Answer)> unlink_ids;
};

void add_withdrawal_routes(web::RouteTable& routes, const std::shared_ptr<ResearcherArea>& area,
                           const ParticipantRights& rights);

} // namespace clicker::researcher
