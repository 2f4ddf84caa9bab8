#include "learner/sokoban/practice.hpp"
#include "learner/sokoban/raza_layout.hpp"

#include <gtest/gtest.h>

using namespace clicker::learner;
using namespace clicker::learner::sokoban;

TEST(SokobanPractice, RandomWalkOfLiveStates)
{
    const World w(raza_layout());
    Rng rng(5);
    const std::vector<PracticeStep> seq = practice_sequence(w, rng);
    ASSERT_EQ(seq.size(), 50u);
    int restarts = 0;
    for (std::size_t i = 0; i < seq.size(); ++i) {
        EXPECT_EQ(w.status(seq[i].state), Status::live);
        EXPECT_LT(seq[i].action, 4u);
        EXPECT_EQ(seq[i].next_state, w.move(seq[i].state, seq[i].action));
        if (i + 1 < seq.size() && seq[i + 1].state != seq[i].next_state) {
            // Only a terminal state breaks the chain; the walk restarts from a start state.
            EXPECT_TRUE(w.is_terminal(seq[i].next_state));
            const Cell b = w.box(seq[i + 1].state);
            bool in_region = false;
            for (const Cell c : w.layout().box_starts)
                in_region = in_region || c == b;
            EXPECT_TRUE(in_region);
            ++restarts;
        }
    }
    EXPECT_GT(restarts, 0); // this seed walks into a terminal state at least once
    Rng again(5);
    const std::vector<PracticeStep> same = practice_sequence(w, again);
    for (std::size_t i = 0; i < seq.size(); ++i) {
        EXPECT_EQ(same[i].state, seq[i].state);
        EXPECT_EQ(same[i].action, seq[i].action);
    }
    Rng other(6);
    EXPECT_EQ(practice_sequence(w, other, 7).size(), 7u);
}
