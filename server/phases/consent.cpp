// consent: the study's consent text, agree or decline. Declining ends the
// study for the participant ("declined"); the answer and the text's version
// are stored in consents.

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
        const json& p = phase.params;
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
    }

    study::Submission validate(const study::ResolvedPhase& phase, const study::Study& s, const json& body) const override
    {
        study::Submission out;
        if (!body.contains("agree") || !body["agree"].is_boolean()) {
            out.errors.push_back({{"item", "agree"}, {"message", wording(s, "choose_one")}});
            return out;
        }
        out.result = {{"agree", body["agree"]}, {"version", phase.params.value("version", "")}};
        out.outcome = body["agree"].get<bool>() ? study::PhaseOutcome::next : study::PhaseOutcome::declined;
        out.ok = true;
        return out;
    }

    void rows(const study::ResolvedPhase&, const std::string& participant_id, const json& result, std::int64_t now,
              study::Rows& out) const override
    {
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
        return {{"agree", reader.agree}};
    }
};

} // namespace

std::shared_ptr<const study::PhaseKind> consent_kind() { return std::make_shared<Consent>(); }

} // namespace clicker::phases
