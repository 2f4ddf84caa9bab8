#pragma once
// A study as Clicker runs it, loaded from studies/<name>/study.json.
// docs/STUDY_FORMAT.md describes the file.

#include "learner/cleanup/layout.hpp"
#include "learner/core/types.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace clicker::study {

struct TrainingBlock {
    std::string environment;             // the environment's name (its command in the 2015 data)
    learner::cleanup::Layout layout;
    int step_interval_ms = 1000;
    std::vector<learner::ActionId> scripted_actions; // the agent's fixed policy, cycled
    std::string reward_key = "r";        // KeyboardEvent.key, lower case
    std::string punish_key = "p";
};

struct Study {
    std::string name;
    std::string title;
    std::filesystem::path folder;
    TrainingBlock training;
};

// One problem in a study file: where (a JSON pointer such as
// "/training/step_interval_ms") and what was expected.
struct StudyError {
    std::string path;
    std::string message;
};

struct StudyLoad {
    std::optional<Study> study;
    std::vector<StudyError> errors; // empty when study is set
};

// Never throws: every problem becomes a StudyError.
[[nodiscard]] StudyLoad load_study(const std::filesystem::path& folder);

} // namespace clicker::study
