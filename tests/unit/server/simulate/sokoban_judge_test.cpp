// The simulated human's judgement in Raza et al.'s maze (raza_layout.cpp):
//   #######
//   #....##      the goal G is (5, 5); the box above it at (5, 4) with the
//   #.:::.#      agent at (5, 3) is one push from winning, so south is
//   #.:::.#      right and every other move wrong; the box at (2, 4) pushed
//   #.:::.#      south lands on the bottom row, a deadlock: wrong.
//   #...#G#
//   #######
#include "learner/sokoban/raza_layout.hpp"
#include "server/simulate/sokoban_judge.hpp"

#include <gtest/gtest.h>

using namespace clicker;
using nlohmann::json;
namespace ls = learner::sokoban;

namespace {

simulate::SokobanJudge raza_judge()
{
    return simulate::SokobanJudge(std::make_shared<const ls::World>(ls::raza_layout()));
}

std::optional<learner::StateId> at(const simulate::SokobanJudge& judge, int ax, int ay, int bx, int by)
{
    return judge.shown_state({{"agent", {{"x", ax}, {"y", ay}}}, {"box", {{"x", bx}, {"y", by}}}});
}

} // namespace

TEST(SokobanJudge, TheShortestBoxPathsMoveIsRightTheOthersWrong)
{
    const auto judge = raza_judge();
    const auto s = at(judge, 5, 3, 5, 4);
    ASSERT_TRUE(s);
    EXPECT_EQ(judge.judge(*s, *judge.action_of("south")), std::optional<bool>(true));
    EXPECT_EQ(judge.judge(*s, *judge.action_of("north")), std::optional<bool>(false));
    EXPECT_EQ(judge.judge(*s, *judge.action_of("west")), std::optional<bool>(false));
    EXPECT_EQ(judge.judge(*s, *judge.action_of("east")), std::optional<bool>(false)); // into the wall
    EXPECT_TRUE(judge.can_suggest_in(*s));
    EXPECT_EQ(judge.suggestible_actions(), 4u);

    const auto trap = at(judge, 2, 3, 2, 4);
    ASSERT_TRUE(trap);
    EXPECT_EQ(judge.judge(*trap, *judge.action_of("south")), std::optional<bool>(false));
}

TEST(SokobanJudge, TheExitOfATerminalStateIsNotJudged)
{
    const auto judge = raza_judge();
    const auto won = at(judge, 5, 4, 5, 5);
    ASSERT_TRUE(won);
    EXPECT_EQ(judge.judge(*won, *judge.action_of("exit")), std::nullopt);
    EXPECT_FALSE(judge.can_suggest_in(*won));
}

TEST(SokobanJudge, TheWireEnvironmentIsTheMazeItDraws)
{
    const ls::World world(ls::raza_layout());
    json walls = json::array();
    for (int y = 0; y < world.layout().height; ++y) {
        for (int x = 0; x < world.layout().width; ++x) {
            if (world.layout().is_wall({x, y})) {
                walls.push_back({{"x", x}, {"y", y}});
            }
        }
    }
    const json env{{"domain", "sokoban"}, {"width", 7}, {"height", 7}, {"walls", walls}, {"goal", {{"x", 5}, {"y", 5}}}};
    const auto layout = simulate::parse_sokoban_environment(env);
    ASSERT_TRUE(layout);
    EXPECT_EQ(layout->walls, world.layout().walls);
    EXPECT_EQ(layout->goal, (ls::Cell{5, 5}));
    EXPECT_FALSE(simulate::parse_sokoban_environment(json::parse(R"({"width":7,"height":7})")));
    EXPECT_FALSE(simulate::parse_sokoban_environment(
        json::parse(R"({"width":2,"height":2,"walls":[{"x":5,"y":0}],"goal":{"x":1,"y":1}})")));
}

TEST(SokobanJudge, PositionsOffTheMazeAreRefused)
{
    const auto judge = raza_judge();
    EXPECT_FALSE(at(judge, 0, 0, 2, 2));   // the agent in a wall
    EXPECT_FALSE(at(judge, 2, 2, 2, 2));   // agent on the box
    EXPECT_FALSE(judge.shown_state(json::parse(R"({"agent":{"x":1,"y":1}})")));
    EXPECT_FALSE(judge.action_of("pull"));
}
