#include "learner/replay/session_replay.hpp"
#include "support/fixture_sessions.hpp"
#include "support/read_text.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

using namespace clicker::learner::replay;
namespace fs = std::filesystem;

namespace {

// "session/episode" of every episode that does not reproduce.
std::vector<std::string> failures(const ReplayOptions& options)
{
    std::vector<std::string> failed;
    for (const fs::path& dir : clicker::testing::lambdas_session_dirs()) {
        const std::vector<EpisodeReplay> replays = replay_session(read_session(dir), options);
        for (std::size_t e = 0; e < replays.size(); ++e) {
            if (!replays[e].reproduced) {
                failed.push_back(dir.filename().string() + "/" + std::to_string(e));
            }
        }
    }
    return failed;
}

} // namespace

// The claim of the whole emulation: every task and strategy belief of the 22
// fixture episodes, prior and every step, within 1e-9 of the log.
TEST(ReplaySession, ReproducesEveryLoggedBeliefOfTheFixtureSessions)
{
    const std::vector<fs::path> dirs = clicker::testing::lambdas_session_dirs();
    ASSERT_EQ(dirs.size(), 5U);
    std::size_t episodes = 0;
    std::size_t reproduced = 0;
    std::size_t steps = 0;
    std::size_t agent_matches = 0;
    std::size_t carried = 0;
    std::size_t dropped = 0;
    double worst = 0.0;
    for (const fs::path& dir : dirs) {
        const std::vector<LoggedEpisode> logged = read_session(dir);
        const std::vector<EpisodeReplay> replays = replay_session(logged);
        ASSERT_EQ(replays.size(), logged.size());
        for (std::size_t e = 0; e < replays.size(); ++e) {
            const EpisodeReplay& r = replays[e];
            EXPECT_TRUE(r.reproduced) << dir.filename() << " episode " << e << " first bad block "
                                      << r.first_bad_block.value_or(0);
            EXPECT_LE(r.max_task_deviation, 1e-9);
            EXPECT_LE(r.max_strategy_deviation, 1e-9);
            EXPECT_EQ(r.task_beliefs.blocks.size(), logged[e].episode.actions.size() + 1);
            EXPECT_TRUE(r.transition_mismatches.empty()) << dir.filename() << " episode " << e;
            EXPECT_TRUE(r.agent_action_mismatches.empty()) << dir.filename() << " episode " << e;
            // The strategy priors chain from episode to episode as the README says.
            EXPECT_LE(r.strategy_prior_chain_deviation, 1e-12) << dir.filename() << " episode " << e;
            ++episodes;
            reproduced += r.reproduced ? 1 : 0;
            steps += r.steps;
            agent_matches += r.agent_action_matches;
            carried += r.carried_over ? 1 : 0;
            dropped += r.dropped_strategy ? 1 : 0;
            worst = std::max({worst, r.max_task_deviation, r.max_strategy_deviation});
        }
    }
    EXPECT_EQ(episodes, 22U);
    EXPECT_EQ(reproduced, 22U);
    EXPECT_LT(worst, 1e-14);
    // Every logged action is the emulated pi_{t*}(s) of the most likely task.
    EXPECT_EQ(agent_matches, steps);
    EXPECT_EQ(carried, 3U); // 1552abb9a8d530_1, 1554991bfad61e_1 and 15549e73e8aac5_2, episode 1 each
    EXPECT_EQ(dropped, 1U); // R+/P- in 1554991bfad61e_1 episode 1
}

// The README's counter-check: episode 1 of 15549e73e8aac5_2 reproduces only
// if the repeated command keeps both its task policies (with their plan
// caches) and its joint; every other fixture episode is indifferent.
TEST(ReplaySession, MisreadingsOfTheCarryOverRuleFail)
{
    const std::vector<std::string> expected{"15549e73e8aac5_2/1"};
    ReplayOptions fresh_policies;
    fresh_policies.keep_policies = false;
    EXPECT_EQ(failures(fresh_policies), expected);

    ReplayOptions refactorised;
    refactorised.keep_joint = false;
    EXPECT_EQ(failures(refactorised), expected);
}

TEST(ReplaySession, WritesTheLoggedLayout)
{
    const fs::path dir = clicker::testing::lambdas_sessions_dir() / "15549904ce1da6_1";
    const std::vector<EpisodeReplay> replays = replay_session(read_session(dir));
    const fs::path out = fs::temp_directory_path() / "clicker_replay_session_test";
    fs::remove_all(out);
    write_replay(out, replays);
    for (std::size_t e = 0; e < replays.size(); ++e) {
        for (const char* ext : {".tbeliefs", ".sbeliefs"}) {
            const std::string name = belief_file_stem(e) + ext;
            const BeliefLog written = parse_belief_log(clicker::testing::read_text(out / name));
            const BeliefLog logged = parse_belief_log(clicker::testing::read_text(dir / name));
            EXPECT_LE(max_abs_difference(written, logged), 1e-9) << name;
        }
    }
    fs::remove_all(out);
}

TEST(ReplaySession, RejectsAFolderWithoutEpisodes)
{
    EXPECT_THROW((void)read_session(clicker::testing::lambdas_sessions_dir() / "no-such-session"), std::invalid_argument);
}
