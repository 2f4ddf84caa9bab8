#pragma once
// The study check of a practice phase (practice_control, practice_feedback):
// its page fields and its block. The study engine's phase check calls this
// instead of the training session's block check, because a practice block
// has no learner: the server itself holds the game.

#include "server/study/checker.hpp"

#include <nlohmann/json.hpp>

#include <set>
#include <string>

namespace clicker::practice {

// `params` is the resolved phase at `path`; every text file it names is
// added to `text_files` (the study loads those).
void check_practice_phase(const std::string& phase_type, const nlohmann::json& params, const std::string& path,
                          study::Checker& c, std::set<std::string>& text_files);

} // namespace clicker::practice
