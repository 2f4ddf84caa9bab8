// consent: the study's consent text, agree or decline. Declining ends the
// study for the participant ("declined"); the answer and the text's version
// are stored in consents. The page also sends what it measured of the device
// (phases/device_facts.hpp), stored in participant_devices; a study with
// requirements that the device falls short of ends here, before anyone is
// asked to consent ("requirements_not_met", with the status screened_out).

#include "server/phases/device_facts.hpp"
#include "server/phases/kinds.hpp"
#include "server/phases/wording.hpp"

#include <SQLiteCpp/Database.h>
#include <SQLiteCpp/Statement.h>

namespace clicker::phases {

namespace {

using nlohmann::json;
using study::Kind;

class Consent final : public study::PhaseKind {
public:
    study::PhaseEnd ends() const override { return study::PhaseEnd::page; }

    void check(const study::ResolvedPhase& phase, const study::Study&, study::Checker& c,
               std::set<std::string>& files) const override
    {
        const json& p = phase.params();
        const std::string& path = phase.source_path;
        c.field(p, path, "version", Kind::string, "the consent text's version, stored with the answer");
        check_text_file(c, p, path, "text", true, files);
        c.field(p, path, "agree_label", Kind::string, "the agree button's label");
        c.field(p, path, "decline_label", Kind::string, "the decline button's label");
        c.field(p, path, "title", Kind::string, "the page title", false);
    }

    void view(const study::ResolvedPhase&, const study::ViewContext& context, json& v) const override
    {
        json& params = v["params"];
        if (params.contains("text")) {
            params["text"] = study::rendered_text(context.study, params["text"].get<std::string>());
        }
        if (context.study.requirements) {
            params["requirements"] = context.study.requirements->to_json();
        }
    }

    study::Submission validate(const study::ResolvedPhase& phase, const study::Study& s, const json& body) const override
    {
        study::Submission out;
        out.result = {{"version", phase.params().value("version", "")}};
        std::vector<std::string> unmet;
        if (body.contains("device")) {
            const DeviceFactsParse device = parse_device_facts(body["device"]);
            if (!device.facts) {
                out.errors.push_back({{"item", "device"}, {"message", device.error}});
                return out;
            }
            if (s.requirements) {
                unmet = unmet_requirements(*device.facts, *s.requirements);
            }
            json& stored = out.result["device"] = device.facts->to_json();
            stored["checked"] = s.requirements.has_value();
            stored["unmet"] = unmet;
        } else if (s.requirements) {
            out.errors.push_back({{"item", "device"},
                                  {"message", "this study checks the device before consent; the page sends what it "
                                              "measured as \"device\""}});
            return out;
        }
        if (!unmet.empty()) {
            // Ends before consent: no answer is asked for or stored.
            out.outcome = study::PhaseOutcome::requirements_not_met;
            out.ok = true;
            return out;
        }
        if (!body.contains("agree") || !body["agree"].is_boolean()) {
            out.errors.push_back({{"item", "agree"}, {"message", wording(s, "choose_one")}});
            return out;
        }
        out.result["agree"] = body["agree"];
        out.outcome = body["agree"].get<bool>() ? study::PhaseOutcome::next : study::PhaseOutcome::declined;
        out.ok = true;
        return out;
    }

    void rows(const study::ResolvedPhase&, const std::string& participant_id, const json& result, std::int64_t now,
              study::Rows& out) const override
    {
        if (result.contains("device")) {
            out.push_back([participant_id, device = result["device"], now](SQLite::Database& db) {
                SQLite::Statement st(db, "INSERT OR REPLACE INTO participant_devices (participant_id, recorded_us, "
                                         "user_agent, viewport_width, viewport_height, device_pixel_ratio, "
                                         "frame_interval_ms, frames_measured, primary_pointer, any_fine_pointer, "
                                         "max_touch_points, visibility_api, requirements_checked, unmet) "
                                         "VALUES (?,?,?,?,?,?,?,?,?,?,?,?,?,?)");
                st.bind(1, participant_id);
                st.bind(2, static_cast<std::int64_t>(now));
                st.bind(3, device.value("user_agent", ""));
                st.bind(4, device.value("viewport_width", 0));
                st.bind(5, device.value("viewport_height", 0));
                st.bind(6, device.value("device_pixel_ratio", 0.0));
                if (device["frame_interval_ms"].is_number()) {
                    st.bind(7, device["frame_interval_ms"].get<double>());
                }
                st.bind(8, device.value("frames_measured", 0));
                st.bind(9, device.value("primary_pointer", "none"));
                st.bind(10, device.value("any_fine_pointer", false) ? 1 : 0);
                st.bind(11, device.value("max_touch_points", 0));
                st.bind(12, device.value("visibility_api", false) ? 1 : 0);
                st.bind(13, device.value("checked", false) ? 1 : 0);
                st.bind(14, device.value("unmet", json::array()).dump());
                st.exec();
            });
        }
        if (!result.contains("agree")) {
            return; // ended by the device check, before consent
        }
        out.push_back([participant_id, result, now](SQLite::Database& db) {
            SQLite::Statement st(db, "INSERT INTO consents (participant_id, version, agreed, answered_us) VALUES (?,?,?,?)");
            st.bind(1, participant_id);
            st.bind(2, result.value("version", ""));
            st.bind(3, result.value("agree", false) ? 1 : 0);
            st.bind(4, static_cast<std::int64_t>(now));
            st.exec();
        });
    }

    json simulated_answer(const json&, const study::SimulatedReader& reader, learner::Rng&) const override
    {
        // A desktop browser at 60 Hz, as the pilots' participants use.
        const json device{{"user_agent", "clicker-simulate (X11; Linux x86_64)"},
                          {"viewport_width", 1280},
                          {"viewport_height", 800},
                          {"device_pixel_ratio", 1.0},
                          {"frame_interval_ms", 16.7},
                          {"frames_measured", 60},
                          {"primary_pointer", "fine"},
                          {"any_fine_pointer", true},
                          {"max_touch_points", 0},
                          {"visibility_api", true}};
        return {{"agree", reader.agree}, {"device", device}};
    }
};

} // namespace

std::shared_ptr<const study::PhaseKind> consent_kind() { return std::make_shared<Consent>(); }

} // namespace clicker::phases
