// completion: the last page. Reaching it completes the participant; it shows
// the "completed" outcome (its text, the panel's completion code and where
// the participant goes next).

#include "server/phases/kinds.hpp"

namespace clicker::phases {

namespace {

class Completion final : public study::PhaseKind {
public:
    study::PhaseEnd ends() const override { return study::PhaseEnd::completion; }

    void check(const study::ResolvedPhase& phase, const study::Study&, study::Checker& c,
               std::set<std::string>&) const override
    {
        c.field(phase.params(), phase.source_path, "title", study::Kind::string, "the page title");
    }

    void view(const study::ResolvedPhase&, const study::ViewContext& context, nlohmann::json& v) const override
    {
        v["outcome"] = context.outcome("completed");
    }
};

} // namespace

std::shared_ptr<const study::PhaseKind> completion_kind() { return std::make_shared<Completion>(); }

} // namespace clicker::phases
