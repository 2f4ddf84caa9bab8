// clicker check --launch: the shipped default study, as shipped, is not
// ready (issue 14: `clicker check` passed it with its "[RESEARCHER: ...]"
// placeholders and sample completion codes); filled in, it is.
#include "server/study/launch_check.hpp"
#include "support/read_text.hpp"
#include "server/phases/kinds.hpp"
#include "server/study/study.hpp"
#include "server/study/study_summary.hpp"

#include "support/temp_dir.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <regex>

using namespace clicker::study;
using nlohmann::json;

namespace {

const std::filesystem::path studies = std::filesystem::path(CLICKER_SOURCE_DIR) / "studies";

// A copy of the shipped need-for-speed, as a researcher would start from it.
std::filesystem::path copy_of_default()
{
    const auto dir = clicker::testing::fresh_temp_dir("launch") / "my-study";
    std::filesystem::copy(studies / "need-for-speed", dir, std::filesystem::copy_options::recursive);
    return dir;
}

// Fills in what the template leaves to the researcher.
void fill_in(const std::filesystem::path& dir)
{
    std::string consent = clicker::testing::read_text(dir / "text" / "consent.md");
    consent = std::regex_replace(consent,
                                 std::regex(R"(\*\*\[RESEARCHER: replace this line with the expected duration[^\n]*)"),
                                 "The study takes about 25 minutes.");
    consent = std::regex_replace(consent, std::regex(R"(\*\*\[RESEARCHER: replace this line with where[^\n]*)"),
                                 "Your answers are stored at the University of Example for 10 years.");
    consent =
        std::regex_replace(consent, std::regex(R"(\*\*\[RESEARCHER: replace this line with your name[^\n]*)"),
                           "Questions: Dr A. Researcher, a.researcher@example.ac.uk; ethics approval EX-2026-17.");
    std::ofstream(dir / "text" / "consent.md") << consent;
    json doc = json::parse(clicker::testing::read_text(dir / "study.json"));
    doc["outcomes"]["completed"]["code"] = "C7Q2K9ZP";
    doc["outcomes"]["screened_out"]["code"] = "C3M8W1RT";
    std::ofstream(dir / "study.json") << doc.dump(2);
}

std::vector<std::string> paths(const std::vector<StudyError>& errors)
{
    std::vector<std::string> out;
    for (const auto& e : errors) {
        out.push_back(e.path);
    }
    return out;
}

} // namespace

TEST(LaunchCheck, TheShippedTemplateIsNotReady)
{
    const auto dir = copy_of_default();
    const auto load = load_study(dir, clicker::phases::standard_catalog());
    ASSERT_TRUE(load.study) << format_errors(load.errors);
    const auto check = check_launch(*load.study, completion_codes_under(studies));
    const std::string text = format_errors(check.problems);
    // Every [RESEARCHER: ...] line of the consent, by file and line.
    for (const char* line : {"text/consent.md:21", "text/consent.md:45", "text/consent.md:53"}) {
        EXPECT_NE(text.find(line), std::string::npos) << line << "\n" << text;
    }
    EXPECT_NE(text.find("placeholder text left in: \"[RESEARCHER: replace this line with the expected duration"),
              std::string::npos)
        << text;
    // The sample codes, and the consent's missing duration and contact.
    EXPECT_NE(text.find("/outcomes/completed/code: \"C1NFSDONE\" is the sample code of the shipped study"),
              std::string::npos)
        << text;
    EXPECT_NE(text.find("/outcomes/screened_out/code"), std::string::npos) << text;
    EXPECT_NE(text.find("the consent names no contact"), std::string::npos) << text;
    EXPECT_EQ(check.problems.size(), 6U) << text;
}

TEST(LaunchCheck, FilledInItIsReady)
{
    const auto dir = copy_of_default();
    fill_in(dir);
    const auto load = load_study(dir, clicker::phases::standard_catalog());
    ASSERT_TRUE(load.study) << format_errors(load.errors);
    const auto check = check_launch(*load.study, completion_codes_under(studies));
    EXPECT_TRUE(check.problems.empty()) << format_errors(check.problems);
}

TEST(LaunchCheck, AConsentWithoutDurationAndNoEstimateAreProblems)
{
    const auto dir = copy_of_default();
    fill_in(dir);
    std::string consent = clicker::testing::read_text(dir / "text" / "consent.md");
    consent = std::regex_replace(consent, std::regex("The study takes about 25 minutes."), "The study is short.");
    std::ofstream(dir / "text" / "consent.md") << consent;
    json doc = json::parse(clicker::testing::read_text(dir / "study.json"));
    doc.erase("estimated_minutes");
    std::ofstream(dir / "study.json") << doc.dump(2);
    const auto load = load_study(dir, clicker::phases::standard_catalog());
    ASSERT_TRUE(load.study) << format_errors(load.errors); // a draft may leave it out
    const auto check = check_launch(*load.study, completion_codes_under(studies));
    ASSERT_EQ(paths(check.problems), (std::vector<std::string>{"/estimated_minutes", "text/consent.md"}))
        << format_errors(check.problems);
    EXPECT_NE(check.problems[1].message.find("states no duration"), std::string::npos);
}

TEST(LaunchCheck, PlaceholdersInStudyJsonAreFoundToo)
{
    const auto dir = copy_of_default();
    fill_in(dir);
    json doc = json::parse(clicker::testing::read_text(dir / "study.json"));
    doc["title"] = "[TODO: a title participants understand]";
    std::ofstream(dir / "study.json") << doc.dump(2);
    const auto load = load_study(dir, clicker::phases::standard_catalog());
    ASSERT_TRUE(load.study);
    const auto check = check_launch(*load.study, completion_codes_under(studies));
    ASSERT_EQ(check.problems.size(), 1U) << format_errors(check.problems);
    EXPECT_EQ(check.problems[0].path.rfind("study.json:", 0), 0U) << check.problems[0].path;
    EXPECT_NE(check.problems[0].message.find("[TODO: a title"), std::string::npos);
}

TEST(LaunchCheck, TheProlificSetUpNamesTheUrlAndEachOutcomesCode)
{
    const auto load = load_study(studies / "need-for-speed", clicker::phases::standard_catalog());
    ASSERT_TRUE(load.study);
    const std::string setup = prolific_setup(*load.study, "https://studies.example.org/s/nfs/");
    EXPECT_NE(
        setup.find("    https://studies.example.org/s/nfs/?PROLIFIC_PID={{%PROLIFIC_PID%}}&STUDY_ID={{%STUDY_ID%}}"
                   "&SESSION_ID={{%SESSION_ID%}}\n"),
        std::string::npos)
        << setup;
    EXPECT_NE(setup.find("    completed     C1NFSDONE  approve and pay\n"), std::string::npos) << setup;
    EXPECT_NE(setup.find("    screened_out  C1NFSSCREEN  screened out"), std::string::npos) << setup;
    EXPECT_NE(setup.find("    declined      (no code: the page asks the participant to return the submission)"),
              std::string::npos)
        << setup;
}
