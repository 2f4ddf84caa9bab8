#include "learner/replay/belief_log.hpp"
#include "support/fixture_sessions.hpp"
#include "support/read_text.hpp"
#include "learner/replay/episode_log.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

using namespace clicker::learner;
using namespace clicker::learner::replay;

namespace {

} // namespace

TEST(ReplayBeliefLog, ParsesBlocksAndNames)
{
    const BeliefLog log = parse_belief_log("0.5 agentInRoom(agent0, room1)\n0.5 blockInRoom(block0, room2)\n##\n"
                                           "0.75 agentInRoom(agent0, room1)\n0.25 blockInRoom(block0, room2)");
    ASSERT_EQ(log.names.size(), 2U);
    EXPECT_EQ(log.names[0], "agentInRoom(agent0, room1)");
    EXPECT_EQ(log.names[1], "blockInRoom(block0, room2)");
    ASSERT_EQ(log.blocks.size(), 2U);
    EXPECT_EQ(log.blocks[1][0], 0.75);
    EXPECT_EQ(log.blocks[1][1], 0.25);
}

TEST(ReplayBeliefLog, RejectsMalformedInput)
{
    EXPECT_THROW((void)parse_belief_log(""), std::invalid_argument);
    EXPECT_THROW((void)parse_belief_log("0.5"), std::invalid_argument);
    EXPECT_THROW((void)parse_belief_log("x balanced"), std::invalid_argument);
    EXPECT_THROW((void)parse_belief_log("1.0 balanced\n##\n1.0 R+/P-"), std::invalid_argument);
    EXPECT_THROW((void)parse_belief_log("1.0 balanced\n##\n##\n1.0 balanced"), std::invalid_argument);
}

TEST(ReplayBeliefLog, FormatsTheLoggedLayout)
{
    BeliefLog log;
    log.names = {"balanced", "R-/P+"};
    log.blocks = {{0.5, 0.5}, {0.99997500062498, 2.5e-5}};
    EXPECT_EQ(format_belief_log(log), "0.5 balanced\n0.5 R-/P+\n##\n0.99997500062498 balanced\n2.5E-5 R-/P+");
}

TEST(ReplayBeliefLog, MaxAbsDifference)
{
    BeliefLog a;
    a.names = {"x", "y"};
    a.blocks = {{0.5, 0.5}, {0.25, 0.75}};
    BeliefLog b = a;
    b.blocks[1][1] = 0.7;
    EXPECT_NEAR(max_abs_difference(a, b), 0.05, 1e-15);
    b.names = {"x", "z"};
    EXPECT_THROW((void)max_abs_difference(a, b), std::invalid_argument);
}

// Reading and writing every belief file of the fixture gives back its bytes.
TEST(ReplayBeliefLog, EveryFixtureFileRoundTripsByteForByte)
{
    std::size_t files = 0;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(clicker::testing::lambdas_sessions_dir())) {
        const std::string ext = entry.path().extension().string();
        if (ext != ".tbeliefs" && ext != ".sbeliefs") {
            continue;
        }
        const std::string text = clicker::testing::read_text(entry.path());
        EXPECT_EQ(format_belief_log(parse_belief_log(text)), text) << entry.path();
        ++files;
    }
    EXPECT_EQ(files, 44U); // 22 episodes, two files each
}

TEST(ReplayEpisodeLog, ParsesStatesActionsAndRewards)
{
    const std::string text =
        "#EL#\n"
        "- {color: red, name: room0, bottom: '0', class: room, left: '0', right: '8', top: '3'}\n"
        "- {color: magenta, name: room1, bottom: '3', class: room, left: '0', right: '11',\n"
        "  top: '12'}\n"
        "- {name: door0, bottom: '3', class: door, left: '2', right: '2', top: '3'}\n"
        "- {color: blue, name: block0, class: block, shape: chair, y: '2', x: '4'}\n"
        "- {direction: south, name: agent0, class: agent, y: '1', x: '5'}\n"
        "\n#ES#\nwest\n-1.0\n"
        "#EL#\n"
        "- {color: red, name: room0, bottom: '0', class: room, left: '0', right: '8', top: '3'}\n"
        "- {color: magenta, name: room1, bottom: '3', class: room, left: '0', right: '11',\n"
        "  top: '12'}\n"
        "- {name: door0, bottom: '3', class: door, left: '2', right: '2', top: '3'}\n"
        "- {color: blue, name: block0, class: block, shape: chair, y: '2', x: '4'}\n"
        "- {direction: west, name: agent0, class: agent, y: '1', x: '4'}\n"
        "\n#ES#\n";
    const EpisodeLog log = parse_episode_log(text);
    ASSERT_EQ(log.states.size(), 2U);
    ASSERT_EQ(log.actions.size(), 1U);
    EXPECT_EQ(log.actions[0], "west");
    EXPECT_EQ(log.rewards[0], -1.0);
    const cleanup::Layout& s0 = log.states[0];
    ASSERT_EQ(s0.rooms.size(), 2U);
    EXPECT_EQ(s0.rooms[1].name, "room1");
    EXPECT_EQ(s0.rooms[1].color, "magenta");
    EXPECT_EQ(s0.rooms[1].bounds.right, 11);
    EXPECT_EQ(s0.rooms[1].bounds.top, 12); // from the continuation line
    ASSERT_EQ(s0.doors.size(), 1U);
    EXPECT_EQ(s0.doors[0].bounds.left, 2);
    ASSERT_EQ(s0.blocks.size(), 1U);
    EXPECT_EQ(s0.blocks[0].shape, "chair");
    EXPECT_EQ(s0.blocks[0].x, 4);
    EXPECT_EQ(s0.blocks[0].y, 2);
    EXPECT_EQ(s0.agent.x, 5);
    EXPECT_EQ(s0.agent.direction, cleanup::Direction::south);
    EXPECT_EQ(log.states[1].agent.direction, cleanup::Direction::west);
    EXPECT_EQ(s0.width, 12);
    EXPECT_EQ(s0.height, 13);
}

TEST(ReplayEpisodeLog, ZeroStepEpisodeAndErrors)
{
    const std::string one_state =
        "#EL#\n- {direction: north, name: agent0, class: agent, y: '1', x: '4'}\n\n#ES#\n";
    const EpisodeLog log = parse_episode_log(one_state);
    EXPECT_EQ(log.states.size(), 1U);
    EXPECT_TRUE(log.actions.empty());
    EXPECT_THROW((void)parse_episode_log(""), std::invalid_argument);
    EXPECT_THROW((void)parse_episode_log("#EL#\n- {class: agent, name: agent0}\n#ES#\n"), std::invalid_argument);
    EXPECT_THROW((void)parse_episode_log(one_state + "north\n"), std::invalid_argument);
    EXPECT_THROW((void)parse_episode_log(one_state + "north\n0.0\n"), std::invalid_argument);
    EXPECT_THROW((void)parse_episode_log("#EL#\n- {direction: up, name: agent0, class: agent, y: '1', x: '4'}\n#ES#\n"),
                 std::invalid_argument);
}

// Every fixture episode has n + 1 states for n steps, and its feedback file
// has one line per step whose last press is the step's reward.
TEST(ReplayEpisodeLog, FixtureEpisodesAgreeWithTheirFeedbackFiles)
{
    std::size_t episodes = 0;
    std::size_t steps = 0;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(clicker::testing::lambdas_sessions_dir())) {
        if (entry.path().extension() != ".episode") {
            continue;
        }
        std::ifstream in(entry.path());
        const EpisodeLog log = read_episode_log(in);
        EXPECT_EQ(log.states.size(), log.actions.size() + 1);
        std::string number = entry.path().stem().string().substr(std::string("episode").size());
        std::ifstream fb(entry.path().parent_path() / ("allFeedback" + number + ".feedback"));
        const auto presses = read_feedback_log(fb);
        ASSERT_EQ(presses.size(), log.actions.size()) << entry.path();
        for (std::size_t i = 0; i < presses.size(); ++i) {
            EXPECT_EQ(presses[i].empty() ? 0.0 : presses[i].back(), log.rewards[i]) << entry.path() << " step " << i;
        }
        ++episodes;
        steps += log.actions.size();
    }
    EXPECT_EQ(episodes, 22U);
    EXPECT_GT(steps, 200U);
}

TEST(ReplayCommandLog, ReadsTheWholeStream)
{
    std::istringstream in("Move the red bag to the blue room");
    EXPECT_EQ(read_command(in), "Move the red bag to the blue room");
}
