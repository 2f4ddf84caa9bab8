// training, tutorial and verification: a block run by a live training
// session over the WebSocket (server/session). The block is checked against
// the study's environments and the learners a session runs; a verification
// that fails is tried again, then ends in "excluded".

#include "server/phases/block_check.hpp"
#include "server/phases/kinds.hpp"

namespace clicker::phases {

namespace {

using nlohmann::json;
using study::Kind;

enum class Role { training, tutorial, verification };

class TrainingBlock final : public study::PhaseKind {
public:
    explicit TrainingBlock(Role role) : role_(role) {}

    study::PhaseEnd ends() const override { return study::PhaseEnd::agent; }
    std::vector<std::string> required_outcomes() const override
    {
        return role_ == Role::verification ? std::vector<std::string>{"excluded"} : std::vector<std::string>{};
    }

    void check(const study::ResolvedPhase& phase, const study::Study& study, study::Checker& c,
               std::set<std::string>&) const override
    {
        const json& p = phase.params();
        const std::string& path = phase.source_path;
        if (const json* block = c.field(p, path, "block", Kind::object, "the training block object")) {
            for (auto& e : check_block(*block, path + "/block", study.resources)) {
                c.fail(std::move(e.path), std::move(e.message));
            }
        }
        if (role_ == Role::verification) {
            if (const json* a = c.field(p, path, "attempts", Kind::integer, "a number of attempts from 2 to 10")) {
                if (a->get<std::int64_t>() < 2 || a->get<std::int64_t>() > 10) {
                    c.fail(path + "/attempts", "expected a number of attempts from 2 to 10 (at least 2: Prolific's guidance)");
                }
            }
        }
    }

    void view(const study::ResolvedPhase& phase, const study::ViewContext& context, json& v) const override
    {
        if (role_ != Role::training) {
            return;
        }
        // "Block k of n" on the trainer's page: this block's place among the flow's training blocks.
        int number = 0;
        int count = 0;
        for (const auto& other : context.flow) {
            if (other.type == "training") {
                ++count;
                number = other.index <= phase.index ? count : number;
            }
        }
        v["block_number"] = number;
        v["block_count"] = count;
    }

    study::PhaseOutcome block_outcome(const study::ResolvedPhase& phase, int attempt, bool passed) const override
    {
        if (role_ != Role::verification || passed) {
            return study::PhaseOutcome::next;
        }
        const int attempts = phase.params().value("attempts", 2);
        return attempt + 1 < attempts ? study::PhaseOutcome::retry : study::PhaseOutcome::excluded;
    }

private:
    Role role_;
};

} // namespace

std::shared_ptr<const study::PhaseKind> training_kind() { return std::make_shared<TrainingBlock>(Role::training); }
std::shared_ptr<const study::PhaseKind> tutorial_kind() { return std::make_shared<TrainingBlock>(Role::tutorial); }
std::shared_ptr<const study::PhaseKind> verification_kind()
{
    return std::make_shared<TrainingBlock>(Role::verification);
}

} // namespace clicker::phases
