#pragma once
// Checking a training-type phase's `block` (docs/STUDY_FORMAT.md, "Training
// blocks") against the study it belongs to: its shape (parse_block) and the
// names it uses (environment, target task, prior tasks, scripted actions), and
// that a live session can run it. The training kinds (phases/training.cpp)
// call this for every training-type phase when a study is loaded or checked.
//
// From study::StudyResources (the study engine's parsed study folder) this
// needs only the Cleanup environments by name (`environment(name)`).

#include "server/study/study_error.hpp"
#include "server/study/study_resources.hpp"
#include "server/training/block_spec.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace clicker::phases {

// Every problem, each with its JSON path (prefixed by json_path) and what was
// expected; empty when the block can run.
[[nodiscard]] std::vector<study::StudyError> check_block(const nlohmann::json& block, const std::string& json_path,
                                                         const study::StudyResources& resources);

// Whether a live session can run this (already parsed) block, and why not.
[[nodiscard]] std::vector<study::StudyError> check_runnable(const training::BlockSpec& spec,
                                                            const std::string& json_path,
                                                            const study::StudyResources& resources);

} // namespace clicker::phases
