#pragma once
// A study folder written by the test: the shipped environments, a study.json
// the test gives, and the text files it names.

#include "server/phases/kinds.hpp"
#include "server/study/study.hpp"
#include "support/read_text.hpp"
#include "support/temp_dir.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <string>

namespace clicker::testing {

// The one-block study the flow tests were written against (the shipped
// need-for-speed study is the full two-dog flow since issue 5).
inline std::filesystem::path shipped_study() { return std::filesystem::path(CLICKER_SOURCE_DIR) / "tests" / "fixtures" / "one-block-study"; }

// A copy of the shipped study folder (texts, environments) with study.json replaced.
inline std::filesystem::path study_folder_with(const std::string& study_json)
{
    const auto dir = fresh_temp_dir("study");
    std::filesystem::copy(shipped_study(), dir, std::filesystem::copy_options::recursive);
    std::ofstream(dir / "study.json") << study_json;
    return dir;
}

// The fixture's study.json, to change and check with errors_of.
inline nlohmann::json shipped_json() { return nlohmann::json::parse(read_text(shipped_study() / "study.json")); }

// What `clicker check` finds in the fixture with `doc` as its study.json.
inline std::vector<study::StudyError> errors_of(const nlohmann::json& doc)
{
    return study::load_study(study_folder_with(doc.dump()), phases::standard_catalog()).errors;
}

} // namespace clicker::testing
