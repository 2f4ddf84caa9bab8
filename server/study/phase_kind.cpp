#include "server/study/phase_kind.hpp"

namespace clicker::study {

std::string_view to_string(PhaseOutcome outcome)
{
    switch (outcome) {
    case PhaseOutcome::next: return "next";
    case PhaseOutcome::retry: return "retry";
    case PhaseOutcome::declined: return "declined";
    case PhaseOutcome::screened_out: return "screened_out";
    case PhaseOutcome::excluded: return "excluded";
    case PhaseOutcome::requirements_not_met: return "requirements_not_met";
    }
    return "next";
}

std::optional<PhaseOutcome> parse_phase_outcome(std::string_view text)
{
    for (const auto o : {PhaseOutcome::next, PhaseOutcome::retry, PhaseOutcome::declined, PhaseOutcome::screened_out,
                         PhaseOutcome::excluded, PhaseOutcome::requirements_not_met}) {
        if (text == to_string(o)) {
            return o;
        }
    }
    return std::nullopt;
}

void PhaseKind::view(const ResolvedPhase&, const ViewContext&, nlohmann::json&) const {}

Submission PhaseKind::validate(const ResolvedPhase&, const Study&, const nlohmann::json&) const
{
    Submission out;
    out.errors.push_back({{"item", ""}, {"message", "this phase is not submitted from the page"}});
    return out;
}

void PhaseKind::rows(const ResolvedPhase&, const std::string&, const nlohmann::json&, std::int64_t, Rows&) const {}

PhaseOutcome PhaseKind::block_outcome(const ResolvedPhase&, int, bool) const { return PhaseOutcome::next; }

nlohmann::json PhaseKind::simulated_answer(const nlohmann::json&, const SimulatedReader&, learner::Rng&) const
{
    return nlohmann::json::object();
}

void PhaseCatalog::add(std::string type, std::shared_ptr<const PhaseKind> kind)
{
    kinds_[std::move(type)] = std::move(kind);
}

const PhaseKind* PhaseCatalog::find(std::string_view type) const
{
    const auto it = kinds_.find(type);
    return it == kinds_.end() ? nullptr : it->second.get();
}

std::vector<std::string> PhaseCatalog::types() const
{
    std::vector<std::string> out;
    for (const auto& [type, kind] : kinds_) {
        out.push_back(type);
    }
    return out;
}

bool PhaseCatalog::runs_block(std::string_view type) const
{
    const PhaseKind* kind = find(type);
    return kind && (kind->ends() == PhaseEnd::agent || kind->ends() == PhaseEnd::practice);
}

} // namespace clicker::study
