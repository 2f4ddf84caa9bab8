#pragma once
// Server-side validation of a page's submission (POST /api/phases/<i>): the
// phase's kind checks its own fields (server/phases/), and every page's
// time on page and paste events ride along. The page validates too, for the
// participant's sake; this is the check that counts. Error messages come
// from the study's "strings", so their wording lives in the study folder.

#include "server/study/flow_resolver.hpp"
#include "server/study/phase_kind.hpp"
#include "server/study/study.hpp"

#include <nlohmann/json.hpp>

namespace clicker::flow {

[[nodiscard]] study::Submission check_submission(const study::ResolvedPhase& phase, const study::Study& study,
                                                 const nlohmann::json& body);

} // namespace clicker::flow
