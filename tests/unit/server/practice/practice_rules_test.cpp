// The practice games on their own: the direct-control pass rule, the seeded
// feedback sequence and the scoring of both input modes, against answers
// worked out by hand on the tiny map (tiny_map.hpp).
#include "server/practice/control_practice.hpp"
#include "server/practice/feedback_practice.hpp"
#include "server/practice/sokoban_json.hpp"

#include "tiny_map.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>

using namespace clicker;
using namespace clicker::practice;
using clicker::testing::AgentCell;

namespace {

AgentCell agent_of(const learner::sokoban::World& w, learner::StateId s) { return {w.agent(s).x, w.agent(s).y}; }

// Plays one hand-written path; returns the last move's result.
MoveResult play(ControlPractice& game, const std::vector<std::string>& path)
{
    MoveResult last = MoveResult::moved;
    for (const auto& name : path) {
        last = game.move(*parse_move(name)).result;
    }
    return last;
}

} // namespace

TEST(ControlPractice, StartsWithTheBoxOnItsStartCellAndAnAgentElsewhere)
{
    const auto world = clicker::testing::tiny_world();
    for (std::uint64_t seed = 0; seed < 20; ++seed) {
        const ControlPractice game(world, 2, 2, seed);
        EXPECT_EQ(world->box(game.state()), (learner::sokoban::Cell{2, 1}));
        EXPECT_EQ(clicker::testing::win_paths().count(agent_of(*world, game.state())), 1u);
    }
}

TEST(ControlPractice, PassesOnlyAfterTheWinsAndTheLossesItAsks)
{
    const auto world = clicker::testing::tiny_world();
    ControlPractice game(world, 2, 1, 42);
    const auto win = [&] { return play(game, clicker::testing::win_paths().at(agent_of(*world, game.state()))); };
    const auto lose = [&] { return play(game, clicker::testing::loss_paths().at(agent_of(*world, game.state()))); };

    EXPECT_EQ(win(), MoveResult::win);
    EXPECT_EQ(game.wins(), 1);
    EXPECT_EQ(game.episode(), 1);
    EXPECT_FALSE(game.passed());
    EXPECT_EQ(lose(), MoveResult::loss);
    EXPECT_EQ(game.losses(), 1);
    EXPECT_FALSE(game.passed()); // one win short
    EXPECT_EQ(lose(), MoveResult::loss);
    EXPECT_EQ(game.losses(), 2);
    EXPECT_FALSE(game.passed()); // extra losses do not stand in for wins
    EXPECT_EQ(win(), MoveResult::win);
    EXPECT_TRUE(game.passed());
    EXPECT_EQ(game.wins(), 2);
    EXPECT_EQ(game.episode(), 4);
}

TEST(ControlPractice, AMoveIntoAWallIsBlockedAndChangesNothing)
{
    const auto world = clicker::testing::tiny_world();
    ControlPractice game(world, 1, 1, 3);
    // Walk to (1,2), the bottom-left corner, then into the west wall.
    const auto to_corner = [&]() {
        const auto path = clicker::testing::win_paths().at(agent_of(*world, game.state()));
        for (std::size_t i = 0; i + 2 < path.size(); ++i) {
            game.move(*parse_move(path[i]));
        }
    };
    to_corner();
    if (agent_of(*world, game.state()) == AgentCell{1, 1}) {
        game.move(*parse_move("south"));
    }
    ASSERT_EQ(agent_of(*world, game.state()), (AgentCell{1, 2}));
    const auto before = game.state();
    const MoveOutcome out = game.move(*parse_move("west"));
    EXPECT_EQ(out.result, MoveResult::blocked);
    EXPECT_EQ(out.after, before);
    EXPECT_EQ(game.state(), before);
    EXPECT_EQ(game.episode(), 0);
}

TEST(ControlPractice, TheSameSeedAndMovesGiveTheSameGame)
{
    const auto world = clicker::testing::tiny_world();
    ControlPractice a(world, 2, 2, 9);
    ControlPractice b(world, 2, 2, 9);
    for (const auto* name : {"east", "north", "west", "west", "east", "south", "north", "east"}) {
        const auto ra = a.move(*parse_move(name));
        const auto rb = b.move(*parse_move(name));
        EXPECT_EQ(ra.before, rb.before);
        EXPECT_EQ(ra.after, rb.after);
        EXPECT_EQ(ra.result, rb.result);
    }
    EXPECT_EQ(a.state(), b.state());
}

TEST(FeedbackPractice, TheSeededSequenceIsReproducibleAndCycles)
{
    const auto world = clicker::testing::tiny_world();
    const FeedbackPractice a(world, PracticeMethod::sfaa, 7, 12, 5);
    const FeedbackPractice b(world, PracticeMethod::sfaa, 7, 12, 5);
    const FeedbackPractice c(world, PracticeMethod::sfaa, 7, 12, 6);
    ASSERT_EQ(a.sequence().size(), 12u);
    bool differs = false;
    for (std::size_t i = 0; i < 12; ++i) {
        EXPECT_EQ(a.sequence()[i].state, b.sequence()[i].state);
        EXPECT_EQ(a.sequence()[i].action, b.sequence()[i].action);
        differs = differs || a.sequence()[i].state != c.sequence()[i].state || a.sequence()[i].action != c.sequence()[i].action;
        // Every listed state is live, so every item can be scored.
        EXPECT_FALSE(world->is_terminal(a.sequence()[i].state));
    }
    EXPECT_TRUE(differs);

    // Wrong answers on purpose, so the streak never ends the practice: after
    // 12 answers the sequence starts again from its first item.
    FeedbackPractice p(world, PracticeMethod::sfaa, 7, 12, 5);
    for (int i = 0; i < 12; ++i) {
        EXPECT_EQ(p.current().position, static_cast<std::size_t>(i));
        EXPECT_EQ(p.current().cycle, 0u);
        const std::string right =
            clicker::testing::win_paths().at(agent_of(*world, p.current().step.state)).front();
        PracticeAnswer wrong;
        wrong.suggestion = *parse_move(right == "south" ? "east" : "south");
        EXPECT_FALSE(p.answer(wrong).correct);
    }
    EXPECT_EQ(p.current().position, 0u);
    EXPECT_EQ(p.current().cycle, 1u);
    EXPECT_EQ(p.current().step.state, p.sequence()[0].state);
}

TEST(FeedbackPractice, ActionAssignmentIsCorrectWhenTheSuggestionIsTheShortestWay)
{
    const auto world = clicker::testing::tiny_world();
    FeedbackPractice p(world, PracticeMethod::sfaa, 4, 50, 11);
    // A wrong suggestion first: the streak starts from zero again.
    {
        const auto cell = agent_of(*world, p.current().step.state);
        const std::string right = clicker::testing::win_paths().at(cell).front();
        PracticeAnswer wrong;
        wrong.suggestion = *parse_move(right == "south" ? "east" : "south");
        const auto out = p.answer(wrong);
        EXPECT_FALSE(out.correct);
        EXPECT_EQ(out.streak, 0);
    }
    for (int i = 1; i <= 4; ++i) {
        const auto cell = agent_of(*world, p.current().step.state);
        PracticeAnswer a;
        a.suggestion = *parse_move(clicker::testing::win_paths().at(cell).front());
        const auto out = p.answer(a);
        EXPECT_TRUE(out.correct);
        EXPECT_EQ(out.streak, i);
        EXPECT_EQ(p.passed(), i == 4);
    }
    EXPECT_EQ(p.answered(), 5u);
    EXPECT_EQ(p.correct_answers(), 4u);
}

TEST(FeedbackPractice, RewardAssignmentIsCorrectWhenRewardMatchesAnOptimalAction)
{
    const auto world = clicker::testing::tiny_world();
    FeedbackPractice p(world, PracticeMethod::sfra, 7, 50, 13);
    int streak = 0;
    for (int i = 0; i < 30 && !p.passed(); ++i) {
        const auto item = p.current();
        const auto cell = agent_of(*world, item.step.state);
        const bool optimal = clicker::testing::win_paths().at(cell).front() == learner::sokoban::action_name(item.step.action);
        PracticeAnswer a;
        // The right answer, except on item 3, where it is flipped.
        const bool flip = i == 3;
        a.feedback = (optimal != flip) ? learner::Feedback::reward : learner::Feedback::punish;
        const auto out = p.answer(a);
        EXPECT_EQ(out.correct, !flip);
        streak = flip ? 0 : streak + 1;
        EXPECT_EQ(out.streak, streak);
    }
    EXPECT_TRUE(p.passed());
    EXPECT_EQ(p.answered(), 4u + 7u); // three right, one flipped, then seven in a row
}

TEST(FeedbackPractice, AnAnswerOfTheOtherModeIsRefused)
{
    const auto world = clicker::testing::tiny_world();
    FeedbackPractice sfra(world, PracticeMethod::sfra, 7, 5, 1);
    PracticeAnswer suggestion;
    suggestion.suggestion = 0;
    EXPECT_THROW(sfra.answer(suggestion), std::invalid_argument);
    FeedbackPractice sfaa(world, PracticeMethod::sfaa, 7, 5, 1);
    PracticeAnswer reward;
    reward.feedback = learner::Feedback::reward;
    EXPECT_THROW(sfaa.answer(reward), std::invalid_argument);
    EXPECT_EQ(sfra.answered(), 0u);
    EXPECT_EQ(sfaa.answered(), 0u);
}

TEST(SokobanJson, TheWireFormatNamesWallsGoalAndCells)
{
    const auto world = clicker::testing::tiny_world();
    const auto env = environment_json(*world);
    EXPECT_EQ(env["domain"], "sokoban");
    EXPECT_EQ(env["width"], 5);
    EXPECT_EQ(env["height"], 4);
    EXPECT_EQ(env["walls"].size(), 20u - 6u); // 20 cells, 6 free
    EXPECT_EQ(env["goal"], (nlohmann::json{{"x", 3}, {"y", 1}}));
    const auto s = world->state({1, 2}, {2, 1});
    EXPECT_EQ(state_json(*world, s), (nlohmann::json{{"agent", {{"x", 1}, {"y", 2}}}, {"box", {{"x", 2}, {"y", 1}}}}));
    EXPECT_EQ(parse_move("west"), std::optional<learner::ActionId>(learner::sokoban::action::west));
    EXPECT_EQ(parse_move("exit"), std::nullopt);
    EXPECT_EQ(parse_move("West"), std::nullopt);
}

TEST(FeedbackPractice, AnItemSaysWhatItsMoveDid)
{
    // On the tiny map: from (1,1) north is a wall (blocked), east pushes the
    // box (pushed), south walks (moved).
    const auto world = clicker::testing::tiny_world();
    const auto at = world->state({1, 1}, {2, 1});
    const auto step = [&](const char* move) {
        const auto a = *parse_move(move);
        return learner::sokoban::PracticeStep{at, a, world->move(at, a)};
    };
    EXPECT_STREQ(move_result(*world, step("north")), "blocked");
    EXPECT_STREQ(move_result(*world, step("east")), "pushed");
    EXPECT_STREQ(move_result(*world, step("south")), "moved");
    // The browser test's sequence (tests/browser/studies/practice-keys, seed 3)
    // shows all three among its first five items, which that test answers.
    const FeedbackPractice seeded(world, PracticeMethod::sfra, 3, 10, 3);
    std::set<std::string> seen;
    for (std::size_t i = 0; i < 5; ++i) {
        seen.insert(move_result(*world, seeded.sequence()[i]));
    }
    EXPECT_EQ(seen, (std::set<std::string>{"blocked", "moved", "pushed"}));
}

