#pragma once
// Validation of one resolved phase (after condition references were
// substituted) against its type's rules. Errors name JSON paths in study.json.

#include "server/study/checker.hpp"
#include "server/study/flow_resolver.hpp"

#include <set>
#include <string>

namespace clicker::study {

struct Study;

// `text_files` collects every text file the phase names (to be read at load).
void check_phase(const ResolvedPhase& phase, const Study& study, Checker& c, std::set<std::string>& text_files);

} // namespace clicker::study
