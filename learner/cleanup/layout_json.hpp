#pragma once
// Loading Cleanup layouts from the JSON of the 2015 fixtures
// (shared/fixtures/lambdas-2015/environments.json): one object of its
// `environments` array holds rooms[], doors[], blocks[], agent and grid.
// Malformed data throws std::invalid_argument naming the field.

#include "learner/cleanup/layout.hpp"

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace clicker::learner::cleanup {

// One environment of the study: its command, tasks and layout.
struct Environment {
    std::string command;
    std::string true_task;                    // empty if the object has none
    std::vector<std::string> task_hypotheses; // in the study's log order
    Layout layout;
};

// The layout of one environment object (text of a JSON object). `grid` is
// optional: without it the grid is max right + 1 by max top + 1.
[[nodiscard]] Layout parse_layout(std::string_view environment_json);
[[nodiscard]] Environment parse_environment(std::string_view environment_json);
// A whole environments.json text: every entry of `environments`.
[[nodiscard]] std::vector<Environment> parse_environments(std::string_view file_json);
// Reads and parses an environments.json file.
[[nodiscard]] std::vector<Environment> load_environments(const std::filesystem::path& file);

} // namespace clicker::learner::cleanup
