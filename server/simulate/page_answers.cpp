#include "server/simulate/page_answers.hpp"

namespace clicker::simulate {

using nlohmann::json;

json answer_phase(const study::PhaseCatalog& kinds, const json& phase, const study::SimulatedReader& reader,
                  learner::Rng& rng)
{
    const study::PhaseKind* kind = kinds.find(phase.value("type", ""));
    json body = kind ? kind->simulated_answer(phase, reader, rng) : json::object();
    if (phase.contains("attempt")) {
        body["attempt"] = phase["attempt"];
    }
    return body;
}

} // namespace clicker::simulate
