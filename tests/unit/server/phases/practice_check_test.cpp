// The study check of practice phases through load_study: a good study loads
// with its practice texts, and a bad practice block is reported with the
// JSON path of the field (not as an unknown training-block field).
#include "server/study/study.hpp"
#include "server/phases/kinds.hpp"

#include "support/temp_dir.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>

using namespace clicker;
using nlohmann::json;

namespace {

const std::filesystem::path good_study =
    std::filesystem::path(CLICKER_SOURCE_DIR) / "tests/integration/practice/study";

// A copy of the integration test's study with phase `index`'s block edited.
std::filesystem::path study_with(int index, const std::function<void(json&)>& edit)
{
    const auto dir = clicker::testing::fresh_temp_dir("practice-check");
    std::filesystem::copy(good_study, dir, std::filesystem::copy_options::recursive);
    std::ifstream in(dir / "study.json");
    json doc = json::parse(in);
    edit(doc["phases"][static_cast<std::size_t>(index)]["block"]);
    std::ofstream(dir / "study.json") << doc.dump(2);
    return dir;
}

} // namespace

TEST(PracticeCheck, AGoodStudyLoadsWithItsPracticeTexts)
{
    const auto load = study::load_study(good_study, clicker::phases::standard_catalog());
    ASSERT_TRUE(load.study) << (load.errors.empty() ? "" : load.errors[0].path + ": " + load.errors[0].message);
    EXPECT_EQ(load.study->texts.count("text/passed.md"), 1u);
    EXPECT_EQ(load.study->texts.count("text/retry.md"), 1u);
}

TEST(PracticeCheck, ABadBlockIsReportedWithItsPath)
{
    const auto load = study::load_study(study_with(2, [](json& b) { b["method"] = "shaping"; }), clicker::phases::standard_catalog());
    ASSERT_FALSE(load.study);
    ASSERT_EQ(load.errors.size(), 1u);
    EXPECT_EQ(load.errors[0].path, "/phases/2/block/method");

    const auto wins = study::load_study(study_with(1, [](json& b) { b["wins"] = 99; }), clicker::phases::standard_catalog());
    ASSERT_FALSE(wins.study);
    ASSERT_EQ(wins.errors.size(), 1u);
    EXPECT_EQ(wins.errors[0].path, "/phases/1/block/wins");
}

TEST(PracticeCheck, AMissingTextFileIsAnError)
{
    const auto load = study::load_study(study_with(3, [](json& b) { b["retry_text"] = "text/nowhere.md"; }), clicker::phases::standard_catalog());
    ASSERT_FALSE(load.study);
    bool named = false;
    for (const auto& e : load.errors) {
        named = named || e.message.find("nowhere.md") != std::string::npos || e.path.find("nowhere.md") != std::string::npos;
    }
    EXPECT_TRUE(named);
}
