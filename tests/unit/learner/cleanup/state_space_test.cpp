#include "learner/cleanup/ascii_map.hpp"
#include "learner/cleanup/state_space.hpp"

#include <gtest/gtest.h>

#include <deque>
#include <set>
#include <tuple>

namespace clicker::learner::cleanup {
namespace {

constexpr ActionId E = id(Action::east);
constexpr ActionId W = id(Action::west);
constexpr ActionId P = id(Action::pull);
constexpr ActionId X = id(Action::noop);

// A corridor of four cells (x 1..4) holding the agent and one block.
const std::vector<std::string> corridor{
    "######", //
    "#A0rr#", //
    "######", //
};

TEST(CleanupStateSpace, CorridorWithPullReachesEveryArrangement)
{
    // Push east moves the block to x 4; pull against the east wall gets the
    // agent past it; pushing west and pulling at the west wall then reach
    // every ordered pair of distinct cells: 4 * 3 = 12 states.
    const StateSpace space(CleanupWorld(layout_from_ascii(corridor, "r")));
    EXPECT_EQ(space.size(), 12U);
    EXPECT_EQ(space.start(), 0U);
    const Positions start = space.positions(0);
    EXPECT_EQ(start.agent_x, 1);
    EXPECT_EQ(start.block_x[0], 2);
    for (int a = 1; a <= 4; ++a) {
        for (int b = 1; b <= 4; ++b) {
            Positions p = start;
            p.agent_x = a;
            p.block_x[0] = b;
            EXPECT_EQ(space.find(p).has_value(), a != b) << a << " " << b;
        }
    }
}

TEST(CleanupStateSpace, CorridorWithoutPullKeepsTheAgentWestOfTheBlock)
{
    // Without pull the agent can never pass the block: pairs a < b, 6 states.
    const StateSpace space(CleanupWorld(layout_from_ascii(corridor, "r"), WorldOptions{false, true}));
    EXPECT_EQ(space.size(), 6U);
    for (StateId s = 0; s < space.size(); ++s) {
        const Positions p = space.positions(s);
        EXPECT_LT(p.agent_x, p.block_x[0]);
        EXPECT_FALSE(space.applicable(s, P));
        EXPECT_EQ(space.next(s, P), StateSpace::none);
    }
}

TEST(CleanupStateSpace, SuccessorsAndMasks)
{
    const StateSpace space(CleanupWorld(layout_from_ascii(corridor, "r")));
    // Start: agent 1, block 2. East pushes the block to 3.
    const StateId s1 = space.next(0, E);
    const Positions p1 = space.positions(s1);
    EXPECT_EQ(p1.agent_x, 2);
    EXPECT_EQ(p1.block_x[0], 3);
    EXPECT_EQ(space.next(0, W), 0U); // wall: stays
    EXPECT_EQ(space.next(0, X), 0U);
    // Start: the block is east with floor behind it -> no pull.
    EXPECT_EQ(space.applicable_mask(0), 0b101111);
    EXPECT_EQ(space.num_applicable(0), 5U);
    // Agent 3, block 4 (wall behind): pull applies and swaps.
    Positions p = space.positions(0);
    p.agent_x = 3;
    p.block_x[0] = 4;
    const StateId s = *space.find(p);
    EXPECT_EQ(space.applicable_mask(s), 0b111111);
    EXPECT_EQ(space.applicable_actions(s), (std::vector<ActionId>{0, 1, 2, 3, 4, 5}));
    const Positions q = space.positions(space.next(s, P));
    EXPECT_EQ(q.agent_x, 4);
    EXPECT_EQ(q.block_x[0], 3);
    EXPECT_THROW((void)space.next(space.size(), E), std::invalid_argument);
    EXPECT_THROW((void)space.next(0, 6), std::invalid_argument);
    EXPECT_GT(space.memory_bytes(), 0U);
}

TEST(CleanupStateSpace, NoopDisabledIsNotApplicable)
{
    const StateSpace space(CleanupWorld(layout_from_ascii(corridor, "r"), WorldOptions{true, false}));
    EXPECT_EQ(space.next(0, X), StateSpace::none);
    EXPECT_EQ(space.applicable_mask(0), 0b001111);
}

// Two blocks in a room with a door to a second room: compare against a
// plain BFS over Positions with world.apply, and check every stored edge.
TEST(CleanupStateSpace, AgreesWithANaiveSearchOverPositions)
{
    const CleanupWorld world(layout_from_ascii({"#######", //
                                                "#bbbbb#", //
                                                "###+###", //
                                                "#rA0rr#", //
                                                "#r1rrr#", //
                                                "#######"},
                                               "br"));
    const StateSpace space(world);

    using Key = std::tuple<int, int, std::vector<int>, std::vector<int>>;
    std::set<Key> seen;
    std::deque<Positions> queue{world.start()};
    seen.insert({world.start().agent_x, world.start().agent_y, world.start().block_x, world.start().block_y});
    while (!queue.empty()) {
        const Positions p = queue.front();
        queue.pop_front();
        for (ActionId a : world.applicable_actions(p)) {
            const Positions q = world.apply(p, a);
            if (seen.insert({q.agent_x, q.agent_y, q.block_x, q.block_y}).second) {
                queue.push_back(q);
            }
        }
    }
    ASSERT_EQ(space.size(), seen.size());

    for (StateId s = 0; s < space.size(); ++s) {
        const Positions p = space.positions(s);
        ASSERT_EQ(space.find(p), s);
        for (ActionId a = 0; a < num_actions; ++a) {
            const bool ok = world.applicable(p, a);
            ASSERT_EQ(space.applicable(s, a), ok);
            if (ok) {
                ASSERT_EQ(space.next(s, a), *space.find(world.apply(p, a)));
            }
        }
    }
    // A configuration that cannot occur (agent on a block) is not found.
    Positions impossible = world.start();
    impossible.agent_x = impossible.block_x[0];
    impossible.agent_y = impossible.block_y[0];
    EXPECT_FALSE(space.find(impossible).has_value());
}

} // namespace
} // namespace clicker::learner::cleanup
