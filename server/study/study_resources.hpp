#pragma once
// What a study folder provides besides study.json, parsed once at load, for
// checks that need it. NOTE for the training-session helper (H7):
// phases::check_block(block, json_path, resources) receives this; resolve
// environment names with `environment(name)`, and any other JSON file the
// study names under "resources" (e.g. Sokoban layouts) via `data_files`.

#include "learner/cleanup/layout_json.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace clicker::study {

struct StudyResources {
    std::filesystem::path folder;                              // the study folder
    std::vector<learner::cleanup::Environment> environments;   // study.json "environments" file (Cleanup layouts)
    std::map<std::string, nlohmann::json> data_files;          // study.json "resources": {"name": "file.json"}

    // The environment whose command is `name`, or nullptr.
    [[nodiscard]] const learner::cleanup::Environment* environment(std::string_view name) const
    {
        for (const auto& e : environments) {
            if (e.command == name) {
                return &e;
            }
        }
        return nullptr;
    }
};

} // namespace clicker::study
