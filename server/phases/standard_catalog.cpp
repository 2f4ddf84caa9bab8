#include "server/phases/kinds.hpp"

namespace clicker::phases {

const study::PhaseCatalog& standard_catalog()
{
    static const study::PhaseCatalog catalog = [] {
        study::PhaseCatalog c;
        c.add("consent", consent_kind());
        c.add("colour_vision", colour_vision_kind());
        c.add("survey", survey_kind());
        c.add("instructions", instructions_kind());
        c.add("prompt", prompt_kind());
        c.add("training", training_kind());
        c.add("tutorial", tutorial_kind());
        c.add("verification", verification_kind());
        c.add("practice_control", practice_control_kind());
        c.add("practice_feedback", practice_feedback_kind());
        c.add("completion", completion_kind());
        return c;
    }();
    return catalog;
}

} // namespace clicker::phases
