// `clicker check` on broken studies: each mistake gives one clear message
// with the JSON path of the bad field.
#include "server/study/study.hpp"
#include "server/phases/kinds.hpp"
#include "server/study/study_summary.hpp"

#include "support/study_fixture.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

using namespace clicker::study;
using clicker::testing::errors_of;
using clicker::testing::shipped_study;
using clicker::testing::study_folder_with;
using nlohmann::json;

namespace {

json shipped() { return clicker::testing::shipped_json(); }

std::string describe(const std::vector<StudyError>& errors) { return format_errors(errors); }

} // namespace

TEST(StudyCheck, TheShippedDefaultStudyIsValid)
{
    const StudyLoad load = load_study(shipped_study(), clicker::phases::standard_catalog());
    ASSERT_TRUE(load.study) << describe(load.errors);
    EXPECT_EQ(load.study->name, "need-for-speed");
    EXPECT_EQ(load.study->cells.size(), 2u);
    const std::string summary = summarise(*load.study);
    EXPECT_NE(summary.find("cells: 2"), std::string::npos) << summary;
    EXPECT_NE(summary.find("speed=fast"), std::string::npos) << summary;
}

TEST(StudyCheck, AMissingFieldNamesItsPath)
{
    json doc = shipped();
    doc["phases"][0].erase("version");
    const auto errors = errors_of(doc);
    ASSERT_EQ(errors.size(), 1u) << describe(errors);
    EXPECT_EQ(errors[0].path, "/phases/0/version");
    EXPECT_NE(errors[0].message.find("missing"), std::string::npos);
}

TEST(StudyCheck, AWrongTypeNamesItsPath)
{
    json doc = shipped();
    doc["phases"][1]["items"][0]["min"] = "eighteen";
    const auto errors = errors_of(doc);
    ASSERT_EQ(errors.size(), 1u) << describe(errors);
    EXPECT_EQ(errors[0].path, "/phases/1/items/0/min");
    EXPECT_NE(errors[0].message.find("expected"), std::string::npos);
}

TEST(StudyCheck, AnUnknownPhaseTypeIsNamed)
{
    json doc = shipped();
    doc["phases"][1]["type"] = "quiz";
    const auto errors = errors_of(doc);
    ASSERT_EQ(errors.size(), 1u) << describe(errors);
    EXPECT_EQ(errors[0].path, "/phases/1/type");
    EXPECT_NE(errors[0].message.find("unknown phase type 'quiz'"), std::string::npos);
}

TEST(StudyCheck, AConditionNamingAnUnknownLearnerIsCaughtAtTheBlock)
{
    json doc = shipped();
    doc["design"]["between"][0]["levels"][1]["values"]["learner"] = "telepathy";
    doc["design"]["between"][0]["levels"][0]["values"]["learner"] = "goal_sabl";
    doc["phases"][2]["block"]["learner"]["type"] = "$condition.learner";
    const auto errors = errors_of(doc);
    ASSERT_EQ(errors.size(), 1u) << describe(errors);
    EXPECT_EQ(errors[0].path, "/phases/2/block/learner/type");
}

TEST(StudyCheck, AnUnknownReferenceIsNamed)
{
    json doc = shipped();
    doc["phases"][2]["block"]["speed"]["interval_ms"] = "$condition.step_ms";
    const auto errors = errors_of(doc);
    ASSERT_FALSE(errors.empty());
    EXPECT_EQ(errors[0].path, "/phases/2/block/speed/interval_ms");
    EXPECT_NE(errors[0].message.find("unknown reference '$condition.step_ms'"), std::string::npos) << describe(errors);
}

TEST(StudyCheck, TheFirstPhaseMustBeTheConsentAndTheLastTheCompletion)
{
    json doc = shipped();
    std::swap(doc["phases"][0], doc["phases"][1]);
    auto errors = errors_of(doc);
    ASSERT_FALSE(errors.empty());
    EXPECT_EQ(errors[0].path, "/phases/0/type");
    doc = shipped();
    doc["phases"].erase(doc["phases"].size() - 1);
    errors = errors_of(doc);
    ASSERT_EQ(errors.size(), 1u) << describe(errors);
    EXPECT_EQ(errors[0].path, "/phases");
}

TEST(StudyCheck, AMissingTextFileIsNamed)
{
    json doc = shipped();
    doc["phases"][0]["text"] = "texts/nope.md";
    const auto errors = errors_of(doc);
    ASSERT_EQ(errors.size(), 1u) << describe(errors);
    EXPECT_NE(errors[0].message.find("texts/nope.md"), std::string::npos);
}

TEST(StudyCheck, SurveyItemsAreChecked)
{
    json doc = shipped();
    doc["phases"][1]["items"][5]["attention_check"]["expect"] = "9";
    doc["phases"][1]["items"][6]["scale"] = "agree7";
    const auto errors = errors_of(doc);
    ASSERT_EQ(errors.size(), 2u) << describe(errors);
    EXPECT_EQ(errors[0].path, "/phases/1/items/5/attention_check/expect");
    EXPECT_EQ(errors[1].path, "/phases/1/items/6/scale");
}

TEST(StudyCheck, ATextFileThatIsNotUtf8IsRefusedByName)
{
    const auto folder = study_folder_with(shipped().dump());
    std::ofstream(folder / "texts" / "consent.md", std::ios::binary | std::ios::trunc) << "Caf\xE9 (Latin-1)\n";
    const auto errors = load_study(folder, clicker::phases::standard_catalog()).errors;
    EXPECT_NE(describe(errors).find("the text file 'texts/consent.md' is not UTF-8 text"), std::string::npos)
        << describe(errors);
}
