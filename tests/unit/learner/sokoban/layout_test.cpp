#include "learner/sokoban/layout.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

using namespace clicker::learner::sokoban;

TEST(SokobanLayout, ParsesEveryCharacter)
{
    const Layout l = parse_layout("\n"
                                  "#####\n"
                                  "#A:.#\n"
                                  "#.B:#\n"
                                  "#..G#\n"
                                  "#####\n");
    EXPECT_EQ(l.width, 5);
    EXPECT_EQ(l.height, 5);
    EXPECT_EQ(l.goal, (Cell{3, 3}));
    ASSERT_TRUE(l.agent.has_value());
    ASSERT_TRUE(l.box.has_value());
    EXPECT_EQ(*l.agent, (Cell{1, 1}));
    EXPECT_EQ(*l.box, (Cell{2, 2}));
    ASSERT_EQ(l.box_starts.size(), 2u);
    EXPECT_EQ(l.box_starts[0], (Cell{2, 1}));
    EXPECT_EQ(l.box_starts[1], (Cell{3, 2}));
    EXPECT_TRUE(l.is_wall(Cell{0, 0}));
    EXPECT_FALSE(l.is_wall(Cell{1, 1}));
    EXPECT_FALSE(l.is_wall(Cell{3, 3}));
    // Outside the map is wall.
    EXPECT_TRUE(l.is_wall(Cell{-1, 2}));
    EXPECT_TRUE(l.is_wall(Cell{5, 2}));
}

TEST(SokobanLayout, MapWithoutBorderAndWindowsLineEnds)
{
    const Layout l = parse_layout("A.\r\n.G\r\n");
    EXPECT_EQ(l.width, 2);
    EXPECT_EQ(l.height, 2);
    EXPECT_EQ(l.goal, (Cell{1, 1}));
    EXPECT_FALSE(l.box.has_value());
}

TEST(SokobanLayout, RejectsMalformedMaps)
{
    EXPECT_THROW((void)parse_layout(""), std::invalid_argument);
    EXPECT_THROW((void)parse_layout("..\n..\n"), std::invalid_argument);      // no goal
    EXPECT_THROW((void)parse_layout("GG\n..\n"), std::invalid_argument);      // two goals
    EXPECT_THROW((void)parse_layout("G..\n..\n"), std::invalid_argument);     // ragged
    EXPECT_THROW((void)parse_layout("G.x\n...\n"), std::invalid_argument);    // unknown char
    EXPECT_THROW((void)parse_layout("GBB\n...\n"), std::invalid_argument);    // two boxes
    EXPECT_THROW((void)parse_layout("GAA\n...\n"), std::invalid_argument);    // two agents
}
