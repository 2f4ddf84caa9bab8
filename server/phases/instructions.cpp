// instructions: pages of rich text the participant reads (Next / Back);
// nothing is stored but the phase's result row.

#include "server/phases/kinds.hpp"

namespace clicker::phases {

namespace {

using nlohmann::json;
using study::Kind;

class Instructions final : public study::PhaseKind {
public:
    study::PhaseEnd ends() const override { return study::PhaseEnd::page; }

    void check(const study::ResolvedPhase& phase, const study::Study&, study::Checker& c,
               std::set<std::string>& files) const override
    {
        const json& p = phase.params();
        const std::string& path = phase.source_path;
        if (const json* pages = c.field(p, path, "pages", Kind::array, "a non-empty list of text files")) {
            if (pages->empty()) {
                c.fail(path + "/pages", "expected a non-empty list of text files");
            }
            for (std::size_t i = 0; i < pages->size(); ++i) {
                if (!(*pages)[i].is_string()) {
                    c.fail(path + "/pages/" + std::to_string(i), "expected a text file in the study folder");
                } else {
                    files.insert((*pages)[i].get<std::string>());
                }
            }
        }
        c.field(p, path, "title", Kind::string, "the page title");
    }

    void view(const study::ResolvedPhase&, const study::ViewContext& context, json& v) const override
    {
        json& params = v["params"];
        json pages = json::array();
        for (const auto& f : params.value("pages", json::array())) {
            pages.push_back(study::rendered_text(context.study, f.get<std::string>()));
        }
        params["pages"] = pages;
    }

    study::Submission validate(const study::ResolvedPhase&, const study::Study&, const json&) const override
    {
        study::Submission out;
        out.ok = true;
        return out;
    }
};

} // namespace

std::shared_ptr<const study::PhaseKind> instructions_kind() { return std::make_shared<Instructions>(); }

} // namespace clicker::phases
