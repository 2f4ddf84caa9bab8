// `clicker replay-burlap` end to end on the 2015 fixture sessions: the proof
// that the goal-directed SABL and the planner emulation are the published ones.
#include "server_process.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

using namespace clicker::testing;
namespace fs = std::filesystem;

namespace {
fs::path fixture_sessions() { return fs::path(CLICKER_FIXTURES_DIR) / "lambdas-2015" / "sessions"; }

std::string read_text(const fs::path& file)
{
    std::ifstream in(file, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}
} // namespace

TEST(ReplayBurlap, ReproducesEveryFixtureEpisodeAndWritesTheLoggedLayout)
{
    ASSERT_TRUE(fs::is_directory(fixture_sessions())) << fixture_sessions();
    const auto out = temp_dir("replay");
    std::vector<std::string> args{"replay-burlap", "--out", out.string()};
    std::size_t sessions = 0;
    for (const auto& entry : fs::directory_iterator(fixture_sessions())) {
        args.push_back(entry.path().string());
        ++sessions;
    }
    const auto result = run_clicker(args);
    EXPECT_EQ(result.exit_code, 0) << result.output;
    EXPECT_NE(result.output.find("reproduced 22 of 22 episodes within 1e-9"), std::string::npos) << result.output;
    // One folder per session, one .tbeliefs and .sbeliefs per logged episode,
    // each with as many blocks as the logged file.
    std::size_t files = 0;
    for (const auto& session : fs::directory_iterator(fixture_sessions())) {
        for (const auto& logged : fs::directory_iterator(session.path())) {
            const auto ext = logged.path().extension();
            if (ext != ".tbeliefs" && ext != ".sbeliefs") {
                continue;
            }
            const fs::path written = out / session.path().filename() / logged.path().filename();
            ASSERT_TRUE(fs::exists(written)) << written;
            const auto blocks = [](const std::string& t) { return std::count(t.begin(), t.end(), '#'); };
            EXPECT_EQ(blocks(read_text(written)), blocks(read_text(logged.path()))) << written;
            ++files;
        }
    }
    EXPECT_EQ(sessions, 5u);
    EXPECT_EQ(files, 44u);
}

TEST(ReplayBurlap, ATamperedLogIsReportedAsNotReproduced)
{
    const auto work = temp_dir("replay-tampered");
    const fs::path session = work / "15528aafee6da9_1";
    fs::copy(fixture_sessions() / "15528aafee6da9_1", session);
    for (const auto& f : fs::directory_iterator(session)) {
        fs::permissions(f.path(), fs::perms::owner_read | fs::perms::owner_write);
    }
    // Change one logged posterior (block 1 of episode 0) in the 4th decimal.
    std::string text = read_text(session / "beliefs000.tbeliefs");
    const auto at = text.find("0.4999999999999999");
    ASSERT_NE(at, std::string::npos);
    text.replace(at, 18, "0.4998999999999999");
    std::ofstream(session / "beliefs000.tbeliefs", std::ios::binary | std::ios::trunc) << text;
    const auto result = run_clicker({"replay-burlap", "--out", (work / "out").string(), session.string()});
    EXPECT_EQ(result.exit_code, 1) << result.output;
    EXPECT_NE(result.output.find("reproduced 3 of 4 episodes within 1e-9"), std::string::npos) << result.output;
}

TEST(ReplayBurlap, UsageErrorsExitTwo)
{
    EXPECT_EQ(run_clicker({"replay-burlap", (fixture_sessions() / "15528aafee6da9_1").string()}).exit_code, 2);
    EXPECT_EQ(run_clicker({"replay-burlap", "--out", temp_dir("replay-usage").string(), "/no/such/folder"}).exit_code, 2);
}

TEST(ReplayBurlap, LanguagePriorsPredictTheLoggedPriorsWithinOneHundredth)
{
    std::vector<std::string> args{"replay-burlap", "--priors", "language", "--out", temp_dir("replay-language").string()};
    for (const auto& entry : fs::directory_iterator(fixture_sessions())) {
        args.push_back(entry.path().string());
    }
    const auto result = run_clicker(args);
    // Predicted priors are not the logged ones bit for bit, so exit 1 is
    // expected; what must hold is the closeness of every predicted prior.
    EXPECT_NE(result.output.find("language priors: 19 episodes computed a prior; 19 within 0.01"), std::string::npos)
        << result.output;
    EXPECT_EQ(run_clicker({"replay-burlap", "--priors", "bogus", "--out", "x", fixture_sessions().string()}).exit_code, 2);
}
