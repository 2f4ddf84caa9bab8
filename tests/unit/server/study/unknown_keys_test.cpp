// Unknown keys anywhere in study.json are errors, with a "did you mean",
// and every error comes in one run (issue 14: `titel`,
// `recruitment.prolifc` and `design.asignment` passed `clicker check`).
#include "server/phases/kinds.hpp"
#include "server/study/study.hpp"
#include "server/study/study_summary.hpp"
#include "server/study/unknown_keys.hpp"

#include "support/study_fixture.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

using namespace clicker::study;
using clicker::testing::errors_of;
using clicker::testing::study_folder_with;
using nlohmann::json;

namespace {

json fixture() { return clicker::testing::shipped_json(); }

const StudyError* at(const std::vector<StudyError>& errors, const std::string& path)
{
    for (const auto& e : errors) {
        if (e.path == path) {
            return &e;
        }
    }
    return nullptr;
}

} // namespace

TEST(UnknownKeys, TheIssuesThreeTyposAreNamedWithTheKeyMeantInOneRun)
{
    json doc = fixture();
    doc["titel"] = doc["title"];
    doc.erase("title");
    doc["recruitment"]["prolifc"] = true;
    doc["design"]["asignment"] = "balanced";
    const auto errors = errors_of(doc);
    ASSERT_EQ(errors.size(), 4U) << format_errors(errors); // the three typos, and the title now missing
    ASSERT_TRUE(at(errors, "/titel")) << format_errors(errors);
    EXPECT_EQ(at(errors, "/titel")->message, "unknown field; did you mean \"title\"?");
    ASSERT_TRUE(at(errors, "/recruitment/prolifc"));
    EXPECT_EQ(at(errors, "/recruitment/prolifc")->message, "unknown field; did you mean \"prolific\"?");
    ASSERT_TRUE(at(errors, "/design/asignment"));
    EXPECT_EQ(at(errors, "/design/asignment")->message, "unknown field; did you mean \"assignment\"?");
    EXPECT_TRUE(at(errors, "/title"));
}

TEST(UnknownKeys, InPhasesItemsOptionsOutcomesAndBlocks)
{
    json doc = fixture();
    doc["phases"][0]["agree_lable"] = "Yes";
    doc["phases"][1]["items"][0]["requried"] = true;
    doc["phases"][1]["items"][1]["options"][0]["valeu"] = "x";
    doc["outcomes"]["completed"]["cdoe"] = "X";
    doc["phases"][2]["block"]["sped"] = json::object();
    doc["phases"][2]["block"]["learner"]["polcy"] = "exact";
    doc["phases"][2]["block"]["labels"]["finsh"] = "Done";
    const auto errors = errors_of(doc);
    EXPECT_EQ(errors.size(), 7U) << format_errors(errors);
    for (const auto& [path, meant] :
         std::vector<std::pair<std::string, std::string>>{{"/phases/0/agree_lable", "agree_label"},
                                                          {"/phases/1/items/0/requried", "required"},
                                                          {"/phases/1/items/1/options/0/valeu", "value"},
                                                          {"/outcomes/completed/cdoe", "code"},
                                                          {"/phases/2/block/sped", "speed"},
                                                          {"/phases/2/block/learner/polcy", "policy"},
                                                          {"/phases/2/block/labels/finsh", "finish"}}) {
        const auto* e = at(errors, path);
        ASSERT_TRUE(e) << path << "\n" << format_errors(errors);
        EXPECT_EQ(e->message, "unknown field; did you mean \"" + meant + "\"?") << path;
    }
}

TEST(UnknownKeys, AKeyLikeNoOtherListsWhatTheObjectTakes)
{
    json doc = fixture();
    doc["recruitment"]["linkedin"] = true;
    const auto errors = errors_of(doc);
    ASSERT_EQ(errors.size(), 1U) << format_errors(errors);
    EXPECT_EQ(errors[0].path, "/recruitment/linkedin");
    EXPECT_EQ(errors[0].message, "unknown field; expected one of direct, mturk, panel, prolific");
}

TEST(UnknownKeys, CommentsAndTheSchemaLinkAreAllowed)
{
    json doc = fixture();
    doc["$schema"] = "../../docs/study.schema.json";
    doc["$comment"] = "a note for the next researcher";
    doc["phases"][1]["$comment"] = "from the 2015 study";
    doc["phases"][2]["block"]["$comment"] = "the paper's speeds";
    const auto load = load_study(study_folder_with(doc.dump()), clicker::phases::standard_catalog());
    EXPECT_TRUE(load.study) << format_errors(load.errors);
}

TEST(UnknownKeys, AKeyValidInOnePhaseTypeIsUnknownInAnother)
{
    json doc = fixture();
    doc["phases"][0]["items"] = json::array(); // a survey's field on the consent
    const auto errors = errors_of(doc);
    ASSERT_EQ(errors.size(), 1U) << format_errors(errors);
    EXPECT_EQ(errors[0].path, "/phases/0/items");
}

TEST(UnknownKeys, AKeyUnderASelectIsCheckedInTheCaseThatHasIt)
{
    json doc = fixture();
    auto& phases = doc["phases"];
    json instructions = {{"type", "instructions"},
                         {"id", "how"},
                         {"title", "How"},
                         {"pages",
                          {{"$select", "speed.id"},
                           {"cases", {{"fast", json::array({"texts/consent.md"})}}},
                           {"default", json::array({"texts/consent.md"})}}}};
    phases.insert(phases.begin() + 1, instructions);
    EXPECT_TRUE(load_study(study_folder_with(doc.dump()), clicker::phases::standard_catalog()).study);
    phases[1]["titel"] = "How";
    const auto errors = errors_of(doc);
    ASSERT_EQ(errors.size(), 1U) << format_errors(errors);
    EXPECT_EQ(errors[0].path, "/phases/1/titel");
}

TEST(UnknownKeys, EveryErrorInOneRunNotInRounds)
{
    // Before, an error at the top level hid every phase error until it was fixed.
    json doc = fixture();
    doc["timeout_minutes"] = 2;                           // top level
    doc["strings"].erase("continue");                     // strings
    doc["phases"][1]["items"][0]["min"] = "eighteen";     // a resolved phase
    doc["phases"][2]["block"]["speed"]["model"] = "fast"; // a block
    const auto errors = errors_of(doc);
    EXPECT_EQ(errors.size(), 4U) << format_errors(errors);
    for (const char* path :
         {"/timeout_minutes", "/strings/continue", "/phases/1/items/0/min", "/phases/2/block/speed/model"}) {
        EXPECT_TRUE(at(errors, path)) << path << "\n" << format_errors(errors);
    }
}

TEST(UnknownKeys, SuggestionsAreTyposNotStrangers)
{
    const std::set<std::string> known{"title", "estimated_minutes", "timeout_minutes", "id", "type"};
    EXPECT_EQ(unknown_key_message("titel", known), "unknown field; did you mean \"title\"?");
    EXPECT_EQ(unknown_key_message("estimated_minute", known), "unknown field; did you mean \"estimated_minutes\"?");
    EXPECT_EQ(unknown_key_message("Title", known), "unknown field; did you mean \"title\"?");
    EXPECT_EQ(unknown_key_message("ix", known), "unknown field; did you mean \"id\"?");
    EXPECT_EQ(unknown_key_message("duration", known),
              "unknown field; expected one of estimated_minutes, id, timeout_minutes, title, type");
    EXPECT_EQ(unknown_key_message("xy", {}), "unknown field");
}

TEST(UnknownKeys, EveryShippedAndTestStudyHasOnlyKnownKeys)
{
    const std::filesystem::path root(CLICKER_SOURCE_DIR);
    std::size_t checked = 0;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(root)) {
        const auto p = entry.path();
        const std::string s = p.string();
        if (p.filename() != "study.json" || s.find("/build") != std::string::npos ||
            s.find("node_modules") != std::string::npos || s.find("/.git/") != std::string::npos) {
            continue;
        }
        const auto load = load_study(p.parent_path(), clicker::phases::standard_catalog());
        EXPECT_TRUE(load.study) << p << "\n" << format_errors(load.errors);
        ++checked;
    }
    EXPECT_GE(checked, 15U);
}
