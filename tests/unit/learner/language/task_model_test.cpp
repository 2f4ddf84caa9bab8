#include "learner/language/task_model.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

using namespace clicker::learner;
using namespace clicker::learner::language;

namespace {

//   4 #########
//   3 #rrr#bbb#      room0 red (x 0..4), room1 blue (x 4..8), door0 at (4, 2)
//   2 #r0r+bbb#      block0 = red bag at (2, 2)
//   1 #Arr#bbb#      agent at (1, 1)
//   0 #########
//     012345678
cleanup::Layout two_rooms()
{
    cleanup::Layout s;
    s.rooms = {{"room0", "red", {0, 4, 0, 4}}, {"room1", "blue", {4, 8, 0, 4}}};
    s.doors = {{"door0", {4, 4, 2, 2}}};
    s.blocks = {{"block0", "red", "bag", 2, 2}};
    s.agent.x = 1;
    s.agent.y = 1;
    s.width = 9;
    s.height = 5;
    return s;
}

std::string spell(const Constraint& c)
{
    std::string out;
    for (const Proposition& p : c) {
        out += (out.empty() ? "" : " & ") + p.name + "(";
        for (std::size_t i = 0; i < p.objects.size(); ++i) {
            out += (i ? "," : "") + p.objects[i];
        }
        out += ")";
    }
    return out;
}

std::vector<std::string> spelled(const std::vector<Constraint>& cs)
{
    std::vector<std::string> out;
    for (const Constraint& c : cs) {
        out.push_back(spell(c));
    }
    std::sort(out.begin(), out.end());
    return out;
}

std::string joined(const std::vector<std::string>& tokens)
{
    std::string out;
    for (const std::string& t : tokens) {
        out += (out.empty() ? "" : " ") + t;
    }
    return out;
}

} // namespace

TEST(TaskModel, TruePropositionsInDomainOrder)
{
    std::vector<std::string> names;
    for (const Proposition& p : true_propositions(two_rooms())) {
        names.push_back(spell({p}));
    }
    EXPECT_EQ(names, (std::vector<std::string>{"agentInRoom(agent0,room0)", "blockInRoom(block0,room0)",
                                               "roomIsBlue(room1)", "roomIsRed(room0)", "blockIsRed(block0)",
                                               "shapeBag(block0)"}));
}

TEST(TaskModel, GroundingsSkipSatisfiedTasks)
{
    const std::vector<TaskGrounding> ts = task_groundings(two_rooms());
    ASSERT_EQ(ts.size(), 2U);
    EXPECT_EQ(ts[0].name, "agentInRoom(agent0, room1)");
    EXPECT_EQ(ts[1].name, "blockInRoom(block0, room1)");
    EXPECT_EQ(ts[0].lifted_probability, 0.5);
    EXPECT_EQ(ts[0].grounding_probability, 1.0);
}

// agentInRoom(agent0, room1): pure {roomIsBlue(room1)}; connective
// agentInRoom(agent0, room0), which brings in room0, described by
// roomIsRed(room0). So: {}, {blue}, {in room0, red room0}, {blue, in room0, red room0}.
TEST(TaskModel, AgentTaskConstraintsByHand)
{
    const std::vector<TaskGrounding> ts = task_groundings(two_rooms());
    EXPECT_EQ(spelled(ts[0].constraints),
              (std::vector<std::string>{"", "agentInRoom(agent0,room0) & roomIsRed(room0)", "roomIsBlue(room1)",
                                        "roomIsBlue(room1) & agentInRoom(agent0,room0) & roomIsRed(room0)"}));
    // The longest one's machine sentence, lifted task first.
    const auto longest = std::max_element(ts[0].constraints.begin(), ts[0].constraints.end(),
                                          [](const Constraint& a, const Constraint& b) { return a.size() < b.size(); });
    EXPECT_EQ(joined(machine_sentence(LiftedTask::agent_in_room, *longest)),
              "agentInRoom agent room roomIsBlue room agentInRoom agent room roomIsRed room");
}

// blockInRoom(block0, room1): 3 pure propositions (roomIsBlue(room1),
// blockIsRed(block0), shapeBag(block0)) give 1 + 7 constraints; the
// connective blockInRoom(block0, room0) with roomIsRed(room0) gives 8 more,
// the largest with 2 + 2 + 2 + 3 + 2 = 11 components.
TEST(TaskModel, BlockTaskConstraintsAndTheComponentCap)
{
    const cleanup::Layout s = two_rooms();
    const Proposition goal{"blockInRoom", {"block", "room"}, {"block0", "room1"}};
    const std::vector<Constraint> all = binding_constraints(s, goal, 12);
    EXPECT_EQ(all.size(), 16U);
    std::size_t largest = 0;
    for (const Constraint& c : all) {
        largest = std::max(largest, component_count(c));
    }
    EXPECT_EQ(largest, 11U);
    EXPECT_EQ(binding_constraints(s, goal, 10).size(), 15U);
    EXPECT_EQ(binding_constraints(s, goal, 0).size(), 1U); // only the empty constraint
}

// Twelve more blocks in the target room make 12 connective propositions with
// 2 descriptions each; constraints over the cap are never generated, so this
// stays small, and none exceeds 12 components.
TEST(TaskModel, CrowdedRoomStaysWithinTheCap)
{
    cleanup::Layout s = two_rooms();
    s.rooms[1].bounds = {4, 20, 0, 4};
    for (int k = 0; k < 12; ++k) {
        s.blocks.push_back({"block" + std::to_string(k + 1), "green", "chair", 5 + k, 1 + (k % 3)});
    }
    const Proposition goal{"blockInRoom", {"block", "room"}, {"block0", "room1"}};
    const std::vector<Constraint> cs = binding_constraints(s, goal, 12);
    for (const Constraint& c : cs) {
        EXPECT_LE(component_count(c), 12U);
    }
    // Without the crowd there are 16; each extra block adds at least
    // {blockInRoom(k, room1), blockIsGreen(k)} and {.., shapeChair(k)}.
    EXPECT_GT(cs.size(), 16U + 2U * 12U);
    EXPECT_LT(cs.size(), 100000U);
}
