#include "server/study/study.hpp"

#include "temp_dir.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

using namespace clicker::study;
namespace fs = std::filesystem;

namespace {

fs::path shipped_study() { return fs::path(CLICKER_SOURCE_DIR) / "studies" / "need-for-speed"; }

// A copy of the shipped study with study.json replaced.
fs::path study_with(const std::string& json)
{
    const auto dir = clicker::testing::fresh_temp_dir("study");
    fs::copy_file(shipped_study() / "environments.json", dir / "environments.json");
    std::ofstream(dir / "study.json") << json;
    return dir;
}

std::vector<std::string> paths_of(const StudyLoad& load)
{
    std::vector<std::string> paths;
    for (const auto& e : load.errors) {
        paths.push_back(e.path);
    }
    return paths;
}

const std::string good = R"({"format":1,"name":"t","title":"T","environments":"environments.json",
  "training":{"environment":"Move to the blue room","step_interval_ms":500,"scripted_actions":["north"]}})";

} // namespace

TEST(Study, LoadsTheShippedDefaultStudy)
{
    const StudyLoad load = load_study(shipped_study());
    ASSERT_TRUE(load.study) << (load.errors.empty() ? "" : load.errors[0].path + ": " + load.errors[0].message);
    EXPECT_EQ(load.study->name, "need-for-speed");
    EXPECT_EQ(load.study->training.environment, "Move to the blue room");
    EXPECT_EQ(load.study->training.layout.rooms.size(), 3u);
    EXPECT_FALSE(load.study->training.scripted_actions.empty());
}

TEST(Study, AValidMinimalStudyLoads) { EXPECT_TRUE(load_study(study_with(good)).study); }

TEST(Study, EachErrorNamesItsJsonPath)
{
    auto replace = [](std::string text, const std::string& from, const std::string& to) {
        text.replace(text.find(from), from.size(), to);
        return text;
    };
    EXPECT_EQ(paths_of(load_study(study_with(replace(good, R"("format":1,)", "")))),
              std::vector<std::string>{"/format"});
    EXPECT_EQ(paths_of(load_study(study_with(replace(good, R"("step_interval_ms":500)", R"("step_interval_ms":"fast")")))),
              std::vector<std::string>{"/training/step_interval_ms"});
    EXPECT_EQ(paths_of(load_study(study_with(replace(good, R"(["north"])", R"(["north","jump"])")))),
              std::vector<std::string>{"/training/scripted_actions/1"});
    EXPECT_EQ(paths_of(load_study(study_with(replace(good, "Move to the blue room", "Move to Mars")))),
              std::vector<std::string>{"/training/environment"});
    EXPECT_EQ(paths_of(load_study(study_with(replace(good, R"("name":"t")", R"("name":"Bad Name!")")))),
              std::vector<std::string>{"/name"});
}

TEST(Study, UnreadableOrNonJsonFilesAreErrorsNotCrashes)
{
    EXPECT_FALSE(load_study("/nonexistent/folder").study);
    EXPECT_FALSE(load_study(study_with("{ not json")).study);
    EXPECT_FALSE(load_study(study_with("[]")).study);
}
