#pragma once
// What `clicker check` prints for a valid study: its phases, conditions,
// counterbalancing cells and expected duration.

#include "server/study/study.hpp"

#include <string>

namespace clicker::study {

[[nodiscard]] std::string summarise(const Study& study);

// "  /path: message" lines, one per error.
[[nodiscard]] std::string format_errors(const std::vector<StudyError>& errors);

} // namespace clicker::study
