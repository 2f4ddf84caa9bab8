#pragma once
// A study folder written by the test: the shipped environments, a study.json
// the test gives, and the text files it names.

#include "support/temp_dir.hpp"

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

inline std::string read_text(const std::filesystem::path& f)
{
    std::ifstream in(f);
    return {std::istreambuf_iterator<char>(in), {}};
}

} // namespace clicker::testing
