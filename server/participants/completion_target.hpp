#pragma once
// Where a finished participant goes: Prolific's completion URL with the
// outcome's code, a panel's redirect template, MTurk's externalSubmit form
// (legacy), or nowhere (direct links; outcomes without a code).

#include "server/study/study.hpp"

#include <map>
#include <string>

#include <nlohmann/json.hpp>

namespace clicker::participants {

struct CompletionTarget {
    std::string kind = "none";                  // "redirect", "form_post", "none"
    std::string url;
    std::map<std::string, std::string> fields;  // for form_post
    [[nodiscard]] nlohmann::json to_json() const;
};

struct ReturnInfo {
    std::string source;
    std::string external_id;
    std::string session_ref;
    std::string return_to;  // MTurk turkSubmitTo
};

// `completion_token` goes with MTurk's form (it needs a field besides assignmentId).
[[nodiscard]] CompletionTarget completion_target(const study::Recruitment& recruitment, const ReturnInfo& who,
                                                 const std::string& code, const std::string& completion_token);

} // namespace clicker::participants
