// The simulated direct-control player wins and loses on purpose: from every
// live state of Raza et al.'s maze, following move_to_win puts the box on
// the goal in exactly the state's distance, and following move_to_lose
// reaches a deadlock without ever winning, wherever a deadlock can be reached.
#include "learner/sokoban/raza_layout.hpp"
#include "server/simulate/control_player.hpp"

#include <gtest/gtest.h>

using namespace clicker;
namespace ls = learner::sokoban;

TEST(ControlPlayer, WinsInTheFewestMovesAndLosesWithoutWinning)
{
    const ls::World world(ls::raza_layout());
    learner::Rng rng(7);
    int live = 0;
    int lost = 0;
    for (learner::StateId start = 0; start < world.num_states(); ++start) {
        if (world.is_terminal(start)) {
            EXPECT_FALSE(simulate::move_to_win(world, start, rng));
            EXPECT_FALSE(simulate::move_to_lose(world, start, rng));
            continue;
        }
        ++live;
        learner::StateId s = start;
        int moves = 0;
        while (world.status(s) == ls::Status::live && moves < 100) {
            const auto m = simulate::move_to_win(world, s, rng);
            ASSERT_TRUE(m);
            s = world.move(s, *m);
            ++moves;
        }
        EXPECT_EQ(world.status(s), ls::Status::win) << world.render(start);
        EXPECT_EQ(moves, world.distance(start)) << world.render(start);

        s = start;
        moves = 0;
        while (world.status(s) == ls::Status::live && moves < 100) {
            const auto m = simulate::move_to_lose(world, s, rng);
            if (!m) {
                break;
            }
            s = world.move(s, *m);
            ++moves;
        }
        EXPECT_NE(world.status(s), ls::Status::win) << world.render(start);
        lost += world.status(s) == ls::Status::loss ? 1 : 0;
        if (world.status(s) != ls::Status::loss) {
            // Only the box right above the goal cannot be lost: nobody can
            // stand on the goal or in the walls beside it to push it elsewhere.
            EXPECT_EQ(world.box(start), (ls::Cell{5, 4})) << world.render(start);
            EXPECT_EQ(moves, 0) << world.render(start);
        }
    }
    EXPECT_EQ(live, 242); // the paper's count (raza_layout.hpp)
    EXPECT_EQ(lost, live - 21); // all but the 21 agent cells around a box at (5, 4)
    // Every start the practice draws (the box on a middle cell) can be lost.
    for (const auto box : world.layout().box_starts) {
        for (std::size_t c = 0; c < world.num_cells(); ++c) {
            if (world.cell(c) == box) {
                continue;
            }
            const auto s = world.state(world.cell(c), box);
            if (!world.is_terminal(s)) {
                EXPECT_TRUE(simulate::move_to_lose(world, s, rng)) << world.render(s);
            }
        }
    }
}
