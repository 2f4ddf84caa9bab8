// prompt: one open question with a free-text answer (e.g. Loftin et al.'s
// "how did you train the dog?"), stored in phase_results.

#include "server/phases/kinds.hpp"
#include "server/phases/simulated_text.hpp"
#include "server/phases/wording.hpp"

#include <random>

namespace clicker::phases {

namespace {

using nlohmann::json;
using study::Kind;

class Prompt final : public study::PhaseKind {
public:
    study::PhaseEnd ends() const override { return study::PhaseEnd::page; }

    void check(const study::ResolvedPhase& phase, const study::Study&, study::Checker& c,
               std::set<std::string>&) const override
    {
        const json& p = phase.params();
        const std::string& path = phase.source_path;
        c.field(p, path, "question", Kind::string, "the question participants see");
        c.field(p, path, "required", Kind::boolean, "true or false", false);
        c.field(p, path, "title", Kind::string, "the page title");
        if (const json* m = c.field(p, path, "max_length", Kind::integer, "a length from 1 to 20000", false)) {
            if (m->get<std::int64_t>() < 1 || m->get<std::int64_t>() > 20000) {
                c.fail(path + "/max_length", "expected a length from 1 to 20000");
            }
        }
    }

    study::Submission validate(const study::ResolvedPhase& phase, const study::Study& s, const json& body) const override
    {
        study::Submission out;
        const json& p = phase.params();
        const json text = body.value("text", json());
        const bool required = p.value("required", true);
        const auto max_length = static_cast<std::size_t>(p.value("max_length", 5000));
        if (!text.is_string() && !text.is_null()) {
            out.errors.push_back({{"item", "text"}, {"message", wording(s, "required")}});
        } else if (required && (text.is_null() || text.get<std::string>().empty())) {
            out.errors.push_back({{"item", "text"}, {"message", wording(s, "required")}});
        } else if (text.is_string() && text.get<std::string>().size() > max_length) {
            out.errors.push_back(
                {{"item", "text"}, {"message", fill(wording(s, "too_long"), "max", std::to_string(max_length))}});
        } else {
            out.result = {{"text", text}, {"question", p.value("question", "")}};
            out.ok = true;
        }
        return out;
    }

    json simulated_answer(const json& phase_view, const study::SimulatedReader& reader, learner::Rng& rng) const override
    {
        const json params = phase_view.value("params", json::object());
        json body = json::object();
        if (params.value("required", true) || std::bernoulli_distribution(0.5)(rng)) {
            body["text"] = simulated_text(static_cast<std::size_t>(params.value("max_length", 5000)), rng);
        }
        body["time_on_page_ms"] = reader.time_on_page_ms;
        body["paste_events"] = json::array();
        return body;
    }
};

} // namespace

std::shared_ptr<const study::PhaseKind> prompt_kind() { return std::make_shared<Prompt>(); }

} // namespace clicker::phases
