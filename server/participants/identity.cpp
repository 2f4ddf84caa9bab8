#include "server/participants/identity.hpp"

namespace clicker::participants {

namespace {

// turkSubmitTo is where the final form posts: only MTurk's own hosts
// (www.mturk.com, workersandbox.mturk.com), compared as the whole host, so
// "https://evil.example/?.mturk.com" is refused.
bool is_mturk_submit_url(const std::string& url)
{
    const std::string scheme = "https://";
    if (url.rfind(scheme, 0) != 0) {
        return false;
    }
    const auto host_end = url.find_first_of("/?#", scheme.size());
    const std::string host = url.substr(scheme.size(), host_end == std::string::npos ? std::string::npos
                                                                                     : host_end - scheme.size());
    return host == "www.mturk.com" || host == "workersandbox.mturk.com";
}

bool valid_id(const std::string& s)
{
    if (s.empty() || s.size() > 128) {
        return false;
    }
    for (const char ch : s) {
        const auto c = static_cast<unsigned char>(ch);
        if (c <= 0x20 || c >= 0x7f) {
            return false;
        }
    }
    return true;
}

std::string get(const std::map<std::string, std::string>& q, const std::string& key)
{
    const auto it = q.find(key);
    return it == q.end() ? std::string{} : it->second;
}

} // namespace

IdentityResult identify(const study::Recruitment& r, const std::map<std::string, std::string>& q)
{
    if (r.prolific && q.count("PROLIFIC_PID")) {
        Identity id{"prolific", get(q, "PROLIFIC_PID"), get(q, "STUDY_ID"), get(q, "SESSION_ID"), "", false};
        if (!valid_id(id.external_id)) {
            return {std::nullopt, "the PROLIFIC_PID in the link is not valid"};
        }
        return {id, ""};
    }
    if (r.mturk && (q.count("assignmentId") || q.count("workerId"))) {
        Identity id{"mturk", get(q, "workerId"), get(q, "hitId"), get(q, "assignmentId"), get(q, "turkSubmitTo"), false};
        if (id.session_ref == "ASSIGNMENT_ID_NOT_AVAILABLE") {
            id.preview = true;
            id.external_id.clear();
            return {id, ""};
        }
        if (!valid_id(id.external_id) || !valid_id(id.session_ref)) {
            return {std::nullopt, "the MTurk link lacks a valid workerId and assignmentId"};
        }
        if (!is_mturk_submit_url(id.return_to)) {
            return {std::nullopt, "turkSubmitTo must be an https://*.mturk.com address"};
        }
        return {id, ""};
    }
    if (r.panel && q.count(r.panel->id_param)) {
        Identity id{"panel", get(q, r.panel->id_param), "",
                    r.panel->session_param.empty() ? "" : get(q, r.panel->session_param), "", false};
        if (!valid_id(id.external_id)) {
            return {std::nullopt, "the panel id in the link is not valid"};
        }
        return {id, ""};
    }
    if (r.direct) {
        return {Identity{"direct", "", "", "", "", false}, ""};
    }
    return {std::nullopt, "this study is open only through its recruitment link"};
}

} // namespace clicker::participants
