// practice_control and practice_feedback: Raza et al.'s practice games
// (server/practice/), which the server itself plays over HTTP: no learner,
// so the block is the practice block's own format.

#include "server/phases/kinds.hpp"
#include "server/practice/practice_block.hpp"

namespace clicker::phases {

namespace {

using nlohmann::json;

class Practice final : public study::PhaseKind {
public:
    explicit Practice(practice::PracticeKind kind) : kind_(kind) {}

    study::PhaseEnd ends() const override { return study::PhaseEnd::practice; }

    void check(const study::ResolvedPhase& phase, const study::Study&, study::Checker& c,
               std::set<std::string>& text_files) const override
    {
        const json& params = phase.params();
        const std::string& path = phase.source_path;
        c.field(params, path, "title", study::Kind::string, "the page title");
        if (const json* intro = c.field(params, path, "intro", study::Kind::string, "a text file in the study folder", false)) {
            text_files.insert(intro->get<std::string>());
        }
        const json* block = c.field(params, path, "block", study::Kind::object, "the practice block object");
        if (!block) {
            return;
        }
        auto parsed = practice::parse_practice_block(kind_, *block, path + "/block");
        for (auto& e : parsed.errors) {
            c.fail(std::move(e.path), std::move(e.message));
        }
        if (parsed.block) {
            for (const auto& f : {parsed.block->passed_text, parsed.block->retry_text}) {
                if (!f.empty()) {
                    text_files.insert(f);
                }
            }
        }
    }

private:
    practice::PracticeKind kind_;
};

} // namespace

std::shared_ptr<const study::PhaseKind> practice_control_kind()
{
    return std::make_shared<Practice>(practice::PracticeKind::control);
}
std::shared_ptr<const study::PhaseKind> practice_feedback_kind()
{
    return std::make_shared<Practice>(practice::PracticeKind::feedback);
}

} // namespace clicker::phases
