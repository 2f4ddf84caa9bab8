#include "server/participants/completion_target.hpp"

#include "server/participants/query_string.hpp"

namespace clicker::participants {

namespace {

std::string fill(std::string text, const std::string& key, const std::string& value)
{
    const std::string mark = "{" + key + "}";
    for (auto at = text.find(mark); at != std::string::npos; at = text.find(mark, at + value.size())) {
        text.replace(at, mark.size(), value);
    }
    return text;
}

} // namespace

nlohmann::json CompletionTarget::to_json() const { return {{"kind", kind}, {"url", url}, {"fields", fields}}; }

CompletionTarget completion_target(const study::Recruitment& r, const ReturnInfo& who, const std::string& code,
                                   const std::string& completion_token)
{
    CompletionTarget t;
    if (who.source == "prolific" && !code.empty()) {
        t.kind = "redirect";
        t.url = "https://app.prolific.com/submissions/complete?cc=" + url_encode(code);
    } else if (who.source == "panel" && r.panel && !code.empty()) {
        t.kind = "redirect";
        t.url = fill(fill(fill(r.panel->redirect, "code", url_encode(code)), "id", url_encode(who.external_id)),
                     "session", url_encode(who.session_ref));
    } else if (who.source == "mturk" && !who.return_to.empty()) {
        // MTurk: a real form POST to <turkSubmitTo>/mturk/externalSubmit
        // (slash normalised) with assignmentId and at least one more field.
        std::string base = who.return_to;
        while (!base.empty() && base.back() == '/') {
            base.pop_back();
        }
        t.kind = "form_post";
        t.url = base + "/mturk/externalSubmit";
        t.fields = {{"assignmentId", who.session_ref}, {"completion_token", completion_token}};
        if (!code.empty()) {
            t.fields["completion_code"] = code;
        }
    }
    return t;
}

} // namespace clicker::participants
