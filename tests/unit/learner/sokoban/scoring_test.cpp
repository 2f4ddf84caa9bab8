#include "learner/sokoban/scoring.hpp"

#include "unit/learner/sokoban/rooms.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

using namespace clicker::learner;
using namespace clicker::learner::sokoban;


TEST(SokobanScoring, RewardAssignmentOracle)
{
    const World w(parse_layout(sokoban_rooms::small_room));
    const StateId s = w.state(Cell{1, 1}, Cell{2, 2}); // optimal: south, east
    EXPECT_TRUE(feedback_correct(w, s, action::east, Feedback::reward));
    EXPECT_FALSE(feedback_correct(w, s, action::east, Feedback::punish));
    EXPECT_TRUE(feedback_correct(w, s, action::north, Feedback::punish));
    EXPECT_FALSE(feedback_correct(w, s, action::west, Feedback::reward));
    EXPECT_THROW((void)feedback_correct(w, s, action::east, Feedback::none), std::invalid_argument);
}

TEST(SokobanScoring, ActionAssignmentOracle)
{
    const World w(parse_layout(sokoban_rooms::small_room));
    const StateId s = w.state(Cell{1, 1}, Cell{2, 2});
    EXPECT_TRUE(suggestion_correct(w, s, action::south));
    EXPECT_TRUE(suggestion_correct(w, s, action::east));
    EXPECT_FALSE(suggestion_correct(w, s, action::north));
    EXPECT_FALSE(suggestion_correct(w, s, action::west));
}
