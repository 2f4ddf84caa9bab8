#pragma once
// Every phase kind Clicker ships (one file each in this folder), and the
// catalog the app layer hands to the study loader. docs/STUDY_FORMAT.md
// describes each type.

#include "server/study/phase_kind.hpp"
#include "server/study/study.hpp"

#include <memory>

namespace clicker::phases {

[[nodiscard]] std::shared_ptr<const study::PhaseKind> consent_kind();
[[nodiscard]] std::shared_ptr<const study::PhaseKind> colour_vision_kind();
[[nodiscard]] std::shared_ptr<const study::PhaseKind> survey_kind();
[[nodiscard]] std::shared_ptr<const study::PhaseKind> instructions_kind();
[[nodiscard]] std::shared_ptr<const study::PhaseKind> prompt_kind();
[[nodiscard]] std::shared_ptr<const study::PhaseKind> training_kind();
[[nodiscard]] std::shared_ptr<const study::PhaseKind> tutorial_kind();
[[nodiscard]] std::shared_ptr<const study::PhaseKind> verification_kind();
[[nodiscard]] std::shared_ptr<const study::PhaseKind> practice_control_kind();
[[nodiscard]] std::shared_ptr<const study::PhaseKind> practice_feedback_kind();
[[nodiscard]] std::shared_ptr<const study::PhaseKind> completion_kind();

// The catalog of every kind above, by its type name; built once.
[[nodiscard]] const study::PhaseCatalog& standard_catalog();

} // namespace clicker::phases
