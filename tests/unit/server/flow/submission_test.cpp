// The server-side check of page submissions: the check that counts.
#include "server/phases/colour_plates.hpp"
#include "server/phases/kinds.hpp"
#include "server/flow/submission.hpp"
#include "server/study/study.hpp"

#include "support/study_fixture.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>

using namespace clicker;
using nlohmann::json;

namespace {

struct SubmissionFixture {
    study::Study s;
    std::vector<study::ResolvedPhase> phases;
    SubmissionFixture()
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
    SubmissionFixture f;
    EXPECT_EQ(flow::check_submission(f.phases[0], f.s, {{"agree", true}}).outcome, study::PhaseOutcome::next);
    EXPECT_EQ(flow::check_submission(f.phases[0], f.s, {{"agree", false}}).outcome, study::PhaseOutcome::declined);
    EXPECT_FALSE(flow::check_submission(f.phases[0], f.s, {{"agree", "yes"}}).ok);
}

TEST(Submission, AValidSurveyIsStoredWithWordingAttentionAndPastes)
{
    SubmissionFixture f;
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
    SubmissionFixture f;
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
    SubmissionFixture f;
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

TEST(Submission, PlatesOfferNoDigitTheirsCanBeMistakenForAndNothingLast)
{
    // Dotted digits are misread by shape (3 as 6 or 8, 5 as 6 or 9, 1 as 7):
    // such a digit is never another answer on the same plate.
    const std::set<std::pair<int, int>> confusable{{0, 6}, {0, 8}, {0, 9}, {1, 4}, {1, 7}, {2, 3}, {2, 7},
                                                   {2, 8}, {3, 5}, {3, 6}, {3, 8}, {3, 9}, {4, 5}, {4, 9},
                                                   {5, 6}, {5, 8}, {5, 9}, {6, 8}, {6, 9}, {8, 9}};
    const json colours = json::array({{{"value", "blue"}, {"label", "Blue"}, {"rgb", "#2255cc"}},
                                      {{"value", "red"}, {"label", "Red"}, {"rgb", "#cc3322"}}});
    std::set<int> digits;
    for (std::uint64_t seed = 1; seed <= 200; ++seed) {
        const json a = phases::generate_plates(seed, 6, colours);
        for (const auto& p : a["plates"]) {
            const auto& c = p["choices"];
            ASSERT_EQ(c.size(), 4u);
            EXPECT_EQ(c.back(), "nothing");
            const int digit = p["digit"].get<int>();
            digits.insert(digit);
            EXPECT_GE(digit, 2);
            for (std::size_t i = 0; i + 1 < c.size(); ++i) {
                const int d = std::stoi(c[i].get<std::string>());
                EXPECT_FALSE(d != digit && confusable.contains({std::min(d, digit), std::max(d, digit)}))
                    << digit << " offered with " << d;
            }
        }
        for (const auto& s : a["swatches"]) {
            EXPECT_EQ(s["choices"].back(), "nothing");
        }
    }
    EXPECT_EQ(digits, (std::set<int>{2, 3, 4, 5, 6, 7, 8, 9}));
}

namespace {

// The shipped need-for-speed study's resolved phase of this id.
struct Shipped {
    study::Study s;
    std::vector<study::ResolvedPhase> phases;
    Shipped()
    {
        auto load = study::load_study(std::filesystem::path(CLICKER_SOURCE_DIR) / "studies" / "need-for-speed",
                                      clicker::phases::standard_catalog());
        s = *load.study;
        std::vector<study::StudyError> errors;
        phases = study::resolve_flow(s, s.cells[0], 1, errors).phases;
    }
    const study::ResolvedPhase& phase(const std::string& id) const
    {
        return *std::find_if(phases.begin(), phases.end(), [&](const auto& p) { return p.id == id; });
    }
};

json background(json techniques, json other = json::object())
{
    return {{"answers",
             {{"age", 30}, {"gender", "woman"}, {"education", "master"}, {"dog_ownership", "never"},
              {"dog_training_experience", "none"}, {"attention_check_1", "1"}, {"dog_training_techniques", techniques}}},
            {"other", other}};
}

std::map<std::string, std::string> errors_of(const study::Submission& c)
{
    std::map<std::string, std::string> out;
    for (const auto& e : c.errors) {
        out[e["item"]] = e["message"];
    }
    return out;
}

} // namespace

TEST(Submission, NoneOfTheseStandsAloneAndOtherTextNeedsOther)
{
    Shipped f;
    const auto& survey = f.phase("background");
    EXPECT_TRUE(flow::check_submission(survey, f.s, background({"none"})).ok);
    EXPECT_TRUE(flow::check_submission(survey, f.s, background({"clicker", "other"}, {{"dog_training_techniques", "Agility"}})).ok);
    const auto both = flow::check_submission(survey, f.s, background({"positive_reinforcement", "none"}));
    EXPECT_FALSE(both.ok);
    EXPECT_EQ(errors_of(both)["dog_training_techniques"], "\"None of these\" cannot be chosen together with other answers.");
    // A description without the "other" choice is not stored (dropped, not
    // refused: tests/fault/low_findings_test.cpp, issue 13).
    const auto stray = flow::check_submission(survey, f.s, background({"clicker"}, {{"dog_training_techniques", "Agility"}}));
    ASSERT_TRUE(stray.ok) << stray.errors.dump();
    for (const auto& row : stray.result["items"]) {
        EXPECT_FALSE(row.contains("other")) << row.dump();
    }
}

TEST(Submission, NoWhyIsAskedAfterNoPreference)
{
    Shipped f;
    const auto& survey = f.phase("post_training");
    json body = {{"answers",
                  {{"strategy", "I rewarded good moves."}, {"speed_preference", "none"}, {"attention_check_2", "4"},
                   {"speed_change_explanation", "It slowed down when unsure."}}},
                 {"other", json::object()}};
    const auto none = flow::check_submission(survey, f.s, body);
    ASSERT_TRUE(none.ok) << none.errors.dump();
    for (const auto& row : none.result["items"]) {
        EXPECT_NE(row["item"], "speed_preference_why"); // not asked, not stored
    }
    body["answers"]["speed_preference_why"] = "Because.";
    EXPECT_FALSE(flow::check_submission(survey, f.s, body).ok); // an answer to a question not asked
    body["answers"]["speed_preference"] = "adaptive";
    EXPECT_TRUE(flow::check_submission(survey, f.s, body).ok);
    body["answers"].erase("speed_preference_why");
    EXPECT_EQ(errors_of(flow::check_submission(survey, f.s, body))["speed_preference_why"], "Please answer this question.");
}
