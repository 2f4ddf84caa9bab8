#include "learner/cleanup/ascii_map.hpp"
#include "learner/cleanup/cleanup_world.hpp"

#include "tests/unit/learner/support/cleanup_maps.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace clicker::learner::cleanup {
namespace {

using namespace clicker::learner::testing;


Positions at(const CleanupWorld& w, int ax, int ay)
{
    Positions p = w.start();
    p.agent_x = ax;
    p.agent_y = ay;
    return p;
}

TEST(CleanupActions, IdsFollowBurlapOrderAndNamesRoundTrip)
{
    EXPECT_EQ(N, 0U);
    EXPECT_EQ(S, 1U);
    EXPECT_EQ(E, 2U);
    EXPECT_EQ(W, 3U);
    EXPECT_EQ(P, 4U);
    EXPECT_EQ(X, 5U);
    for (ActionId a = 0; a < num_actions; ++a) {
        EXPECT_EQ(parse_action(action_name(a)), a);
    }
    EXPECT_EQ(action_name(P), "pull");
    EXPECT_FALSE(parse_action("North").has_value());
    EXPECT_THROW((void)action_name(6), std::invalid_argument);
    EXPECT_EQ(parse_direction("west"), Direction::west);
    EXPECT_FALSE(parse_direction("up").has_value());
}

TEST(CleanupAscii, ParsesTheBlueRoomMap)
{
    const Layout l = layout_from_ascii(blue_room_map, "gbr");
    ASSERT_EQ(l.rooms.size(), 3U);
    EXPECT_EQ(l.rooms[0].color, "green");
    EXPECT_EQ(l.rooms[0].bounds.left, 0);
    EXPECT_EQ(l.rooms[0].bounds.right, 4);
    EXPECT_EQ(l.rooms[0].bounds.bottom, 4);
    EXPECT_EQ(l.rooms[0].bounds.top, 8);
    EXPECT_EQ(l.rooms[2].bounds.top, 4);
    EXPECT_EQ(l.rooms[2].bounds.right, 8);
    ASSERT_EQ(l.doors.size(), 2U);
    EXPECT_EQ(l.doors[0].bounds.left, 2);
    EXPECT_EQ(l.doors[1].bounds.left, 6);
    EXPECT_EQ(l.agent.x, 4);
    EXPECT_EQ(l.agent.y, 2);
    EXPECT_EQ(l.width, 9);
    EXPECT_EQ(l.height, 9);
    const CleanupWorld w(l);
    EXPECT_EQ(to_ascii(w, w.start()), blue_room_map);
}

TEST(CleanupAscii, RejectsWallsThatDisagreeWithTheRooms)
{
    std::vector<std::string> bad = blue_room_map;
    bad[4] = "##r###+##"; // a door cell drawn as floor: the border there is not a wall
    EXPECT_THROW((void)layout_from_ascii(bad, "gbr"), std::invalid_argument);
    EXPECT_THROW((void)layout_from_ascii(blue_room_map, "gb"), std::invalid_argument); // 'r' unknown
}

TEST(CleanupWorld, MovesWallsAndDoors)
{
    const CleanupWorld w(layout_from_ascii(blue_room_map, "gbr"));
    Positions p = w.start(); // (4, 2) facing south
    p = w.apply(p, N);
    EXPECT_EQ(p.agent_x, 4);
    EXPECT_EQ(p.agent_y, 3);
    EXPECT_EQ(p.direction, Direction::north);
    // (4, 4) is a wall of the red room: the move fails but the agent turns.
    p.direction = Direction::south;
    const Positions blocked = w.apply(p, N);
    EXPECT_EQ(blocked.agent_x, 4);
    EXPECT_EQ(blocked.agent_y, 3);
    EXPECT_EQ(blocked.direction, Direction::north);
    const Positions west = w.apply(p, W);
    EXPECT_EQ(west.direction, Direction::west);
    EXPECT_EQ(west.agent_x, 3);
    // Through door0 at (2, 4) into the green room.
    Positions q = at(w, 2, 3);
    q = w.apply(q, N);
    EXPECT_EQ(q.agent_y, 4);
    EXPECT_TRUE(w.agent_in_door(q, 0));
    EXPECT_FALSE(w.agent_in_room(q, 0)); // a door cell is on the border, not inside
    EXPECT_FALSE(w.agent_in_room(q, 2));
    // In the door the green room's walls apply: (1, 4) and (3, 4) are walls.
    EXPECT_EQ(w.apply(q, E).agent_x, 2);
    EXPECT_EQ(w.apply(q, W).agent_x, 2);
    q = w.apply(q, N);
    EXPECT_EQ(q.agent_y, 5);
    EXPECT_TRUE(w.agent_in_room(q, 0));
    EXPECT_EQ(w.room_containing(2, 5), 0U);
    EXPECT_EQ(w.room_containing_closed(2, 4), 0U);
    EXPECT_EQ(w.room_containing_closed(4, 4), 0U); // first room in object order
    EXPECT_FALSE(w.room_containing(4, 4).has_value());
    // noop changes nothing, direction included.
    EXPECT_EQ(w.apply(q, X), q);
}

TEST(CleanupWorld, ApplicableActions)
{
    const CleanupWorld w(layout_from_ascii(blue_room_map, "gbr"));
    EXPECT_EQ(w.applicable_actions(w.start()), (std::vector<ActionId>{N, S, E, W, X}));
    EXPECT_THROW((void)w.apply(w.start(), P), std::invalid_argument); // no block to pull
    const CleanupWorld no_noop(layout_from_ascii(blue_room_map, "gbr"), WorldOptions{true, false});
    EXPECT_EQ(no_noop.applicable_actions(no_noop.start()), (std::vector<ActionId>{N, S, E, W}));
    EXPECT_THROW((void)no_noop.apply(no_noop.start(), X), std::invalid_argument);
    EXPECT_THROW((void)w.apply(w.start(), 6), std::invalid_argument);
}

// One room, interior x 1..5, y 1..3, two blocks.
const std::vector<std::string> box_map{
    "#######", // 4
    "#rrrrr#", // 3
    "#rA01r#", // 2
    "#rrrrr#", // 1
    "#######", // 0
};

TEST(CleanupWorld, PushMovesOneBlockUnlessWallOrBlockBehind)
{
    const CleanupWorld w(layout_from_ascii(box_map, "r"));
    Positions p = w.start(); // agent (2,2), block0 (3,2), block1 (4,2)
    // Pushing east: block0 would enter block1's cell -> nothing moves, agent turns.
    Positions q = w.apply(p, E);
    EXPECT_EQ(q.agent_x, 2);
    EXPECT_EQ(q.block_x, (std::vector<int>{3, 4}));
    EXPECT_EQ(q.direction, Direction::east);
    // Agent (3,2) west of block1 (4,2), block0 out of the way.
    p.block_x = {2, 4};
    p.block_y = {3, 2};
    p.agent_x = 3;
    q = w.apply(p, E); // block1 (4,2) -> (5,2)
    EXPECT_EQ(q.agent_x, 4);
    EXPECT_EQ(q.block_x[1], 5);
    EXPECT_EQ(q.block_y[1], 2);
    const Positions r = w.apply(q, E); // (6,2) is wall: nothing moves
    EXPECT_EQ(r.agent_x, 4);
    EXPECT_EQ(r.block_x[1], 5);
    EXPECT_TRUE(w.block_in_room(q, 1, 0));
    
}

TEST(CleanupWorld, PullNeedsWallOrBlockBehindAndFacesTheBlock)
{
    const CleanupWorld w(layout_from_ascii(box_map, "r"));
    Positions p = w.start();
    p.agent_x = 4;
    p.agent_y = 2;
    p.block_x = {5, 1};
    p.block_y = {2, 1}; // block0 east of the agent, against the east wall
    ASSERT_EQ(w.block_to_pull(p), 0U);
    Positions q = w.apply(p, P);
    EXPECT_EQ(q.agent_x, 5);
    EXPECT_EQ(q.agent_y, 2);
    EXPECT_EQ(q.block_x[0], 4);
    EXPECT_EQ(q.block_y[0], 2);
    EXPECT_EQ(q.direction, Direction::west); // moved east, faces the block

    // Block north with the wall behind: agent moves north, faces south.
    p.block_x = {4, 1};
    p.block_y = {3, 1};
    q = w.apply(p, P);
    EXPECT_EQ(q.agent_y, 3);
    EXPECT_EQ(q.block_y[0], 2);
    EXPECT_EQ(q.direction, Direction::south);

    // Free space behind the adjacent block: pull not applicable.
    p.block_x = {3, 1};
    p.block_y = {2, 1}; // west of the agent, (2,2) behind it is floor
    EXPECT_FALSE(w.block_to_pull(p).has_value());
    EXPECT_FALSE(w.applicable(p, P));
    EXPECT_EQ(w.applicable_actions(p), (std::vector<ActionId>{N, S, E, W, X}));

    // A block behind the adjacent block also allows pull (west: agent 4, b0 3, b1 2).
    p.block_x = {3, 2};
    p.block_y = {2, 2};
    ASSERT_EQ(w.block_to_pull(p), 0U);
    q = w.apply(p, P);
    EXPECT_EQ(q.agent_x, 3);
    EXPECT_EQ(q.block_x[0], 4);
    EXPECT_EQ(q.direction, Direction::east);

    // Candidates are tested N, S, E, W: with blocks north (wall behind) and
    // south (wall behind) the north one is swapped.
    Positions two = w.start();
    two.agent_x = 3;
    two.agent_y = 2;
    two.block_x = {3, 3};
    two.block_y = {1, 3}; // block0 south, block1 north
    EXPECT_EQ(w.block_to_pull(two), 1U);

    // Pull disabled: never applicable.
    const CleanupWorld no_pull(layout_from_ascii(box_map, "r"), WorldOptions{false, true});
    EXPECT_FALSE(no_pull.applicable(two, P));
    EXPECT_THROW((void)no_pull.apply(two, P), std::invalid_argument);
}

// Two stacked rooms joined by a door at (2,2); which room's walls apply in
// the door depends on the rooms' order.
TEST(CleanupWorld, WallsComeFromTheFirstRoomHoldingTheAgent)
{
    // Agent in the door, green room first: the green room's walls apply, and
    // (2,0) is not on its border, so the block is pushed into the red wall.
    Layout l = layout_from_ascii({"#####", "#gAg#", "##+##", "#r0r#", "#####"}, "gr");
    CleanupWorld w(l);
    Positions p = w.start();
    p.agent_x = 2;
    p.agent_y = 2;
    Positions q = w.apply(p, S);
    EXPECT_EQ(q.agent_y, 1);
    EXPECT_EQ(q.block_y[0], 0);

    // The same cells with the red room first: its bottom wall stops the push.
    Layout reversed = l;
    std::swap(reversed.rooms[0], reversed.rooms[1]);
    const CleanupWorld w2(reversed);
    q = w2.apply(p, S);
    EXPECT_EQ(q.agent_y, 2);
    EXPECT_EQ(q.block_y[0], 1);
    EXPECT_EQ(q.direction, Direction::south);
}

TEST(CleanupWorld, ValidatesLayouts)
{
    Layout l = layout_from_ascii(blue_room_map, "gbr");
    Layout bad = l;
    bad.agent.x = 0; // on a wall
    EXPECT_THROW(CleanupWorld{bad}, std::invalid_argument);
    bad = l;
    bad.rooms[1].name = "room0";
    EXPECT_THROW(CleanupWorld{bad}, std::invalid_argument);
    bad = l;
    bad.rooms[0].bounds.right = 20;
    EXPECT_THROW(CleanupWorld{bad}, std::invalid_argument);
    bad = l;
    bad.width = 0;
    EXPECT_THROW(CleanupWorld{bad}, std::invalid_argument);
    bad = l;
    bad.blocks.push_back(Block{"block0", "red", "bag", 4, 2}); // on the agent
    EXPECT_THROW(CleanupWorld{bad}, std::invalid_argument);
    const CleanupWorld w(l);
    Positions wrong = w.start();
    wrong.block_x.push_back(1);
    wrong.block_y.push_back(1);
    EXPECT_THROW((void)w.apply(wrong, N), std::invalid_argument);
    EXPECT_EQ(w.room_index("room2"), 2U);
    EXPECT_THROW((void)w.room_index("room9"), std::invalid_argument);
}

} // namespace
} // namespace clicker::learner::cleanup
