#include "server/flow/submission.hpp"

#include "server/study/phase_kind.hpp"

namespace clicker::flow {

namespace {

using nlohmann::json;

// Time on page and paste events ride along with text answers (disclosed in the consent).
void common_fields(const json& body, json& result)
{
    if (body.contains("time_on_page_ms") && body["time_on_page_ms"].is_number()) {
        const double t = body["time_on_page_ms"].get<double>();
        if (t >= 0 && t < 1e9) {
            result["time_on_page_ms"] = static_cast<std::int64_t>(t);
        }
    }
    json pastes = json::array();
    if (body.contains("paste_events") && body["paste_events"].is_array()) {
        for (const auto& p : body["paste_events"]) {
            if (pastes.size() >= 200 || !p.is_object()) {
                break;
            }
            const json item = p.value("item", json());
            const json t = p.value("t", json());
            const json length = p.value("length", json());
            if (item.is_string() && item.get<std::string>().size() <= 64 && t.is_number() && length.is_number_integer()) {
                pastes.push_back({{"item", item}, {"t", t}, {"length", length}});
            }
        }
    }
    result["paste_events"] = pastes;
}

} // namespace

study::Submission check_submission(const study::ResolvedPhase& phase, const study::Study& study, const json& body)
{
    if (!body.is_object()) {
        study::Submission out;
        out.errors.push_back({{"item", ""}, {"message", study.strings.value("required", "required")}});
        return out;
    }
    const study::PhaseKind* kind = study.phase_kinds ? study.phase_kinds->find(phase.type) : nullptr;
    if (!kind || kind->ends() != study::PhaseEnd::page) {
        study::Submission out;
        out.errors.push_back({{"item", ""}, {"message", "this phase is not submitted from the page"}});
        return out;
    }
    study::Submission out = kind->validate(phase, study, body);
    if (out.ok) {
        common_fields(body, out.result);
    }
    return out;
}

} // namespace clicker::flow
