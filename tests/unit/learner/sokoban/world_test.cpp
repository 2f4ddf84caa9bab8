#include "learner/sokoban/world.hpp"

#include "unit/learner/sokoban/rooms.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <stdexcept>

using namespace clicker::learner;
using namespace clicker::learner::sokoban;

namespace {

// A corridor: the box can only travel east, and only if the agent is west of it.
const char* const corridor = "#######\n"
                             "#A.B.G#\n"
                             "#######\n";

std::vector<ActionId> sorted(std::vector<ActionId> v)
{
    std::sort(v.begin(), v.end());
    return v;
}

} // namespace

TEST(SokobanWorld, EnumeratesAgentBoxPairs)
{
    const World w(parse_layout(sokoban_rooms::small_room));
    EXPECT_EQ(w.num_cells(), 9u);
    EXPECT_EQ(w.num_states(), 72u);
    EXPECT_EQ(World::num_actions(), 5u);
    std::set<std::pair<int, int>> seen;
    for (StateId s = 0; s < w.num_states(); ++s) {
        const Cell a = w.agent(s);
        const Cell b = w.box(s);
        EXPECT_NE(a, b);
        EXPECT_EQ(w.state(a, b), s);
        seen.insert({a.y * 5 + a.x, b.y * 5 + b.x});
    }
    EXPECT_EQ(seen.size(), 72u);
    EXPECT_THROW((void)w.state(Cell{0, 0}, Cell{2, 2}), std::invalid_argument); // wall
    EXPECT_THROW((void)w.state(Cell{2, 2}, Cell{2, 2}), std::invalid_argument); // same cell
    EXPECT_THROW((void)w.agent(72), std::invalid_argument);
}

TEST(SokobanWorld, MovesPushesAndBumps)
{
    const World w(parse_layout(sokoban_rooms::small_room));
    const StateId s = w.state(Cell{1, 2}, Cell{2, 2});
    // Push east: the box moves one cell, the agent takes its place.
    EXPECT_EQ(w.move(s, action::east), w.state(Cell{2, 2}, Cell{3, 2}));
    // Plain moves.
    EXPECT_EQ(w.move(s, action::north), w.state(Cell{1, 1}, Cell{2, 2}));
    EXPECT_EQ(w.move(s, action::south), w.state(Cell{1, 3}, Cell{2, 2}));
    // Into a wall: nothing moves.
    EXPECT_EQ(w.move(s, action::west), s);
    // A push of the box into a wall: nothing moves.
    const StateId against = w.state(Cell{1, 2}, Cell{2, 2});
    const StateId pushed = w.move(against, action::east); // box now at (3, 2), against the east wall
    EXPECT_EQ(w.move(pushed, action::east), pushed);
}

TEST(SokobanWorld, DeadlocksAreExactInTheRoom)
{
    const World w(parse_layout(sokoban_rooms::small_room));
    // Only (2,2), (3,2) and (2,3) let the box reach (3,3); every agent cell works there.
    int live = 0;
    int win = 0;
    int loss = 0;
    for (StateId s = 0; s < w.num_states(); ++s) {
        const Cell b = w.box(s);
        const bool box_ok = b == Cell{2, 2} || b == Cell{3, 2} || b == Cell{2, 3};
        switch (w.status(s)) {
        case Status::live:
            ++live;
            EXPECT_TRUE(box_ok);
            break;
        case Status::win:
            ++win;
            EXPECT_EQ(b, (Cell{3, 3}));
            EXPECT_EQ(w.distance(s), 0);
            break;
        case Status::loss:
            ++loss;
            EXPECT_FALSE(box_ok);
            EXPECT_EQ(w.distance(s), unreachable);
            break;
        }
    }
    EXPECT_EQ(live, 24);
    EXPECT_EQ(win, 8);
    EXPECT_EQ(loss, 40);
    // Box in the non-goal corner (1,1): lost.
    EXPECT_EQ(w.status(w.state(Cell{2, 2}, Cell{1, 1})), Status::loss);
    // Box along the west wall (1,2), not a corner, still lost.
    EXPECT_EQ(w.status(w.state(Cell{2, 2}, Cell{1, 2})), Status::loss);
}

TEST(SokobanWorld, DeadlockDependsOnTheAgentToo)
{
    const World w(parse_layout(corridor));
    // Agent west of the box: two moves east... walk, push, push = 3.
    const StateId good = w.state(Cell{1, 1}, Cell{3, 1});
    EXPECT_EQ(w.status(good), Status::live);
    EXPECT_EQ(w.distance(good), 3);
    EXPECT_EQ(w.optimal_actions(good), std::vector<ActionId>{action::east});
    // Agent east of the box: it can never get behind it.
    const StateId shut_out = w.state(Cell{4, 1}, Cell{3, 1});
    EXPECT_EQ(w.status(shut_out), Status::loss);
    ASSERT_TRUE(w.fixed_start().has_value());
    EXPECT_EQ(*w.fixed_start(), good);
}

TEST(SokobanWorld, OptimalActionsIncludeEveryTie)
{
    const World w(parse_layout(sokoban_rooms::small_room));
    // From (1,1), box (2,2): east-then-south and south-then-east both take
    // 5 moves (worked by hand: step, push, two steps around, push).
    const StateId s = w.state(Cell{1, 1}, Cell{2, 2});
    EXPECT_EQ(w.distance(s), 5);
    EXPECT_EQ(sorted(w.optimal_actions(s)), (std::vector<ActionId>{action::south, action::east}));
    EXPECT_TRUE(w.is_optimal(s, action::east));
    EXPECT_FALSE(w.is_optimal(s, action::north)); // bump: stays, never optimal
    // Box at (3,2) on the east wall, agent above it: one push south.
    const StateId last = w.state(Cell{3, 1}, Cell{3, 2});
    EXPECT_EQ(w.distance(last), 1);
    EXPECT_EQ(w.optimal_actions(last), std::vector<ActionId>{action::south});
}

TEST(SokobanWorld, TerminalStatesHaveOnlyExit)
{
    const World w(parse_layout(sokoban_rooms::small_room));
    const StateId live = w.state(Cell{3, 1}, Cell{3, 2});
    EXPECT_EQ(w.applicable_actions(live).size(), 4u);
    // The winning push pays 0 and does not end the episode ...
    const Transition push = w.step(live, action::south);
    const StateId won = w.state(Cell{3, 2}, Cell{3, 3});
    EXPECT_EQ(push.next_state, won);
    EXPECT_EQ(push.reward, 0.0);
    EXPECT_FALSE(push.terminal);
    // ... the exit from the won state pays +1 and ends it.
    EXPECT_EQ(w.applicable_actions(won), std::vector<ActionId>{action::exit});
    EXPECT_EQ(w.optimal_actions(won), std::vector<ActionId>{action::exit});
    const Transition out = w.step(won, action::exit);
    EXPECT_EQ(out.reward, 1.0);
    EXPECT_TRUE(out.terminal);
    EXPECT_EQ(out.next_state, won);
    // A deadlock's exit pays -1.
    const StateId lost = w.state(Cell{2, 2}, Cell{1, 1});
    const Transition lose = w.step(lost, action::exit);
    EXPECT_EQ(lose.reward, -1.0);
    EXPECT_TRUE(lose.terminal);
    // Wrong action kinds are rejected.
    EXPECT_THROW((void)w.step(live, action::exit), std::invalid_argument);
    EXPECT_THROW((void)w.step(won, action::north), std::invalid_argument);
    EXPECT_THROW((void)w.step(live, 7), std::invalid_argument);
    EXPECT_THROW((void)w.step(won, 7), std::invalid_argument);
}

TEST(SokobanWorld, CustomRewards)
{
    const World w(parse_layout(sokoban_rooms::small_room), Rewards{10.0, -5.0, -0.5});
    const StateId live = w.state(Cell{3, 1}, Cell{3, 2});
    EXPECT_EQ(w.step(live, action::west).reward, -0.5);
    EXPECT_EQ(w.step(w.state(Cell{3, 2}, Cell{3, 3}), action::exit).reward, 10.0);
    EXPECT_EQ(w.step(w.state(Cell{2, 2}, Cell{1, 1}), action::exit).reward, -5.0);
}

TEST(SokobanWorld, RendersTheState)
{
    const World w(parse_layout(sokoban_rooms::small_room));
    EXPECT_EQ(w.render(w.state(Cell{1, 1}, Cell{2, 2})), "#####\n"
                                                         "#A..#\n"
                                                         "#.B.#\n"
                                                         "#..G#\n"
                                                         "#####\n");
    EXPECT_EQ(w.render(w.state(Cell{3, 2}, Cell{3, 3})), "#####\n"
                                                         "#...#\n"
                                                         "#..A#\n"
                                                         "#..*#\n"
                                                         "#####\n");
}

TEST(SokobanWorld, ApplicableTableMatchesStates)
{
    const World w(parse_layout(sokoban_rooms::small_room));
    const auto table = applicable_table(w);
    ASSERT_EQ(table.size(), w.num_states());
    for (StateId s = 0; s < w.num_states(); ++s)
        EXPECT_EQ(table[s].size(), w.is_terminal(s) ? 1u : 4u);
}

TEST(SokobanWorld, RejectsBadStarts)
{
    EXPECT_THROW(World(parse_layout("#G#\n")), std::invalid_argument);   // one free cell
    EXPECT_FALSE(World(parse_layout("A.G\n")).fixed_start().has_value()); // agent without box
    const World no_region(parse_layout(corridor));
    Rng rng(1);
    EXPECT_THROW((void)no_region.sample_start(rng), std::logic_error);
    EXPECT_EQ(action_name(action::exit), "exit");
    EXPECT_THROW((void)action_name(5), std::invalid_argument);
}
