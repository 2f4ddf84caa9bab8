#include "learner/sokoban/raza_layout.hpp"
#include "learner/sokoban/world.hpp"

#include <gtest/gtest.h>

#include <map>
#include <set>

using namespace clicker::learner;
using namespace clicker::learner::sokoban;

// The numbers the paper states (shared/seeds/002, sections 6-8).
TEST(RazaLayout, MatchesThePaperDescription)
{
    const World w(raza_layout());
    EXPECT_EQ(w.num_cells(), 23u);    // "The modified domain had 23 free spaces."
    EXPECT_EQ(w.num_states(), 506u);  // "506 unique states"
    // The goal is the bottom-right free cell.
    const Cell goal = w.layout().goal;
    for (std::size_t i = 0; i < w.num_cells(); ++i) {
        EXPECT_LE(w.cell(i).x, goal.x);
        EXPECT_LE(w.cell(i).y, goal.y);
    }
    // Box starts: the middle three cells of each row and column of the 5x5 room.
    std::set<std::pair<int, int>> starts;
    for (const Cell c : w.layout().box_starts)
        starts.insert({c.x, c.y});
    std::set<std::pair<int, int>> middle;
    for (int y = 2; y <= 4; ++y)
        for (int x = 2; x <= 4; ++x)
            middle.insert({x, y});
    EXPECT_EQ(starts, middle);
}

TEST(RazaLayout, StatusAndTieCounts)
{
    const World w(raza_layout());
    int live = 0;
    int win = 0;
    std::map<std::size_t, int> ties;
    std::set<std::pair<int, int>> live_boxes;
    for (StateId s = 0; s < w.num_states(); ++s) {
        if (w.status(s) == Status::win)
            ++win;
        if (w.status(s) != Status::live)
            continue;
        ++live;
        live_boxes.insert({w.box(s).x, w.box(s).y});
        ++ties[w.optimal_actions(s).size()];
    }
    EXPECT_EQ(live, 242); // "This resulted in 242 unique states."
    EXPECT_EQ(win, 22);
    EXPECT_EQ(live_boxes.size(), 11u); // 242 = 11 box cells x 22 agent cells
    // The paper's hand labels found 104 and 3; the exact counts for this map:
    EXPECT_EQ(ties[1], 128);
    EXPECT_EQ(ties[2], 108);
    EXPECT_EQ(ties[3], 6);
    EXPECT_EQ(ties.count(0), 0u);
    EXPECT_EQ(ties.count(4), 0u);
}

TEST(RazaLayout, PushingTheBoxOntoTheBottomRowIsTheTrap)
{
    const World w(raza_layout());
    // Box just above the bottom row, agent above it: south looks closer to
    // the goal but deadlocks (Figure 3).
    const StateId s = w.state(Cell{2, 3}, Cell{2, 4});
    EXPECT_EQ(w.status(s), Status::live);
    const StateId pushed = w.move(s, action::south);
    EXPECT_EQ(w.box(pushed), (Cell{2, 5}));
    EXPECT_EQ(w.status(pushed), Status::loss);
    EXPECT_FALSE(w.is_optimal(s, action::south));
}

TEST(RazaLayout, StartSamplingFollowsThePaper)
{
    const World w(raza_layout());
    const std::set<std::pair<int, int>> region = [&] {
        std::set<std::pair<int, int>> r;
        for (const Cell c : w.layout().box_starts)
            r.insert({c.x, c.y});
        return r;
    }();
    Rng rng(20240601);
    std::set<StateId> seen;
    for (int i = 0; i < 20000; ++i) {
        const StateId s = w.sample_start(rng);
        EXPECT_TRUE(region.count({w.box(s).x, w.box(s).y}) == 1);
        EXPECT_EQ(w.status(s), Status::live); // every start of this map is live
        seen.insert(s);
    }
    EXPECT_EQ(seen.size(), 9u * 22u); // every box start with every other cell

    Rng a(7);
    Rng b(7);
    for (int i = 0; i < 100; ++i)
        EXPECT_EQ(w.sample_start(a), w.sample_start(b));
}
