#pragma once
// Who a starting participant is, read from the landing URL's query by the
// study's recruitment adapters: Prolific (PROLIFIC_PID, STUDY_ID,
// SESSION_ID), a generic panel (configured parameter names), MTurk (legacy:
// workerId, assignmentId, hitId, turkSubmitTo) or a direct link (no id).

#include "server/study/study.hpp"

#include <map>
#include <optional>
#include <string>

namespace clicker::participants {

struct Identity {
    std::string source;        // "prolific", "panel", "mturk", "direct"
    std::string external_id;   // empty for direct links (each start is a new participant)
    std::string study_ref;     // STUDY_ID / hitId
    std::string session_ref;   // SESSION_ID / assignmentId / the panel's session parameter
    std::string return_to;     // MTurk turkSubmitTo
    bool preview = false;      // MTurk preview: show the description, create nothing
};

struct IdentityResult {
    std::optional<Identity> identity;
    std::string error;         // why the link was refused (for the error page and the log)
};

// External ids are 1 to 128 printable ASCII characters without spaces.
[[nodiscard]] IdentityResult identify(const study::Recruitment& recruitment,
                                      const std::map<std::string, std::string>& query);

} // namespace clicker::participants
