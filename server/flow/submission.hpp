#pragma once
// Server-side validation of a phase's submission from the page (consent,
// instructions, survey, prompt, colour_vision). The page validates too, for
// the participant's sake; this is the check that counts. Error messages come
// from the study's "strings", so their wording lives in the study folder.

#include "server/study/flow_resolver.hpp"
#include "server/study/study.hpp"

#include <nlohmann/json.hpp>

#include <string>

namespace clicker::flow {

struct SubmissionCheck {
    bool ok = false;
    nlohmann::json errors = nlohmann::json::array(); // [{"item": id, "message": text}]
    nlohmann::json result = nlohmann::json::object(); // what is stored
    std::string outcome = "next";                     // "next", "declined", "screened_out"
};

// `plates`: the phase's generated colour plates (with answers) for colour_vision.
[[nodiscard]] SubmissionCheck check_submission(const study::ResolvedPhase& phase, const study::Study& study,
                                               const nlohmann::json& body, const nlohmann::json& plates);

} // namespace clicker::flow
