// The server-side check of page submissions: the check that counts.
#include "server/phases/colour_plates.hpp"
#include "server/phases/kinds.hpp"
#include "server/flow/submission.hpp"
#include "server/study/study.hpp"

#include "support/study_fixture.hpp"

#include <gtest/gtest.h>

using namespace clicker;
using nlohmann::json;

namespace {

struct Fixture {
    study::Study s;
    std::vector<study::ResolvedPhase> phases;
    Fixture()
    {
        auto load = study::load_study(clicker::testing::shipped_study(), clicker::phases::standard_catalog());
        s = *load.study;
        std::vector<study::StudyError> errors;
        phases = study::resolve_flow(s, s.cells[0], 1, errors).phases;
    }
};

json good_survey()
{
    return {{"answers",
             {{"age", 30}, {"gender", "woman"}, {"dog_ownership", "never"}, {"training_experience", "none"},
              {"techniques", {"clicker", "other"}}, {"attention_1", "1"}, {"games", "4"}}},
            {"other", {{"techniques", "Agility"}}},
            {"time_on_page_ms", 12345},
            {"paste_events", {{{"item", "techniques"}, {"t", 100.5}, {"length", 7}}}}};
}

} // namespace

TEST(Submission, ConsentAgreeAndDecline)
{
    Fixture f;
    EXPECT_EQ(flow::check_submission(f.phases[0], f.s, {{"agree", true}}).outcome, study::PhaseOutcome::next);
    EXPECT_EQ(flow::check_submission(f.phases[0], f.s, {{"agree", false}}).outcome, study::PhaseOutcome::declined);
    EXPECT_FALSE(flow::check_submission(f.phases[0], f.s, {{"agree", "yes"}}).ok);
}

TEST(Submission, AValidSurveyIsStoredWithWordingAttentionAndPastes)
{
    Fixture f;
    const auto c = flow::check_submission(f.phases[1], f.s, good_survey());
    ASSERT_TRUE(c.ok) << c.errors.dump();
    EXPECT_EQ(c.result["items"].size(), 7u);
    EXPECT_EQ(c.result["items"][4]["other"], "Agility");
    EXPECT_EQ(c.result["items"][5]["attention_pass"], true);
    EXPECT_EQ(c.result["time_on_page_ms"], 12345);
    EXPECT_EQ(c.result["paste_events"].size(), 1u);
    EXPECT_EQ(c.result["items"][0]["wording"], "Your age in years");
}

TEST(Submission, EachBadAnswerGetsTheStudysMessage)
{
    Fixture f;
    json body = good_survey();
    body["answers"]["age"] = 12;
    body["answers"]["gender"] = "robot";
    body["answers"].erase("dog_ownership");
    body["answers"]["games"] = "9";
    body["other"].erase("techniques");
    const auto c = flow::check_submission(f.phases[1], f.s, body);
    EXPECT_FALSE(c.ok);
    std::map<std::string, std::string> by_item;
    for (const auto& e : c.errors) {
        by_item[e["item"]] = e["message"];
    }
    EXPECT_EQ(by_item["age"], "Please enter a whole number from 18 to 110.");
    EXPECT_EQ(by_item["gender"], "Please choose one answer.");
    EXPECT_EQ(by_item["dog_ownership"], "Please answer this question.");
    EXPECT_EQ(by_item["games"], "Please choose one answer.");
    EXPECT_EQ(by_item["techniques"], "Please answer this question.");
    EXPECT_EQ(c.errors.size(), 5u);
}

TEST(Submission, AFailedAttentionCheckIsRecordedNotRejected)
{
    Fixture f;
    json body = good_survey();
    body["answers"]["attention_1"] = "4";
    const auto c = flow::check_submission(f.phases[1], f.s, body);
    ASSERT_TRUE(c.ok);
    EXPECT_EQ(c.result["items"][5]["attention_pass"], false);
}

TEST(Submission, ColourPlatesAreSeededAndCheckedOnTheServer)
{
    const json colours = json::array({{{"value", "blue"}, {"label", "Blue"}, {"rgb", "#2255cc"}},
                                      {{"value", "red"}, {"label", "Red"}, {"rgb", "#cc3322"}}});
    const json a = phases::generate_plates(99, 4, colours);
    EXPECT_EQ(a, phases::generate_plates(99, 4, colours));
    EXPECT_NE(a, phases::generate_plates(100, 4, colours));
    ASSERT_EQ(a["plates"].size(), 5u);
    int controls = 0;
    for (const auto& p : a["plates"]) {
        controls += p["kind"] == "control";
        EXPECT_NE(std::find(p["choices"].begin(), p["choices"].end(), json("nothing")), p["choices"].end());
        EXPECT_NE(std::find(p["choices"].begin(), p["choices"].end(), p["answer"]), p["choices"].end());
    }
    EXPECT_EQ(controls, 1);
    const json pub = phases::public_plates(a);
    EXPECT_EQ(pub, phases::public_plates(a)); // the same dots every time
    ASSERT_EQ(pub["plates"].size(), a["plates"].size());
    for (const auto& p : pub["plates"]) {
        // Dots and colours only: neither the digit nor which colours draw it.
        for (const char* key : {"answer", "digit", "layout_seed", "figure", "ground", "palette", "jitter"}) {
            EXPECT_FALSE(p.contains(key)) << key;
        }
        EXPECT_GT(p["dots"].size(), 400u);
        EXPECT_LE(p["dots"].size(), 900u);
        for (const auto& d : p["dots"]) {
            ASSERT_EQ(d.size(), 4u);
            EXPECT_LT(d[3].get<std::size_t>(), p["colours"].size());
        }
    }
    EXPECT_FALSE(pub["swatches"][0].contains("answer"));
}
