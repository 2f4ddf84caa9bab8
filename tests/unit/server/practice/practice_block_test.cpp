// Reading a practice block: the paper's defaults, and one clear message with
// the JSON path for each kind of mistake.
#include "server/practice/practice_block.hpp"

#include "learner/sokoban/raza_layout.hpp"

#include <gtest/gtest.h>

using namespace clicker::practice;
using nlohmann::json;

namespace {

std::vector<std::string> paths(const PracticeBlockParse& p)
{
    std::vector<std::string> out;
    for (const auto& e : p.errors) {
        out.push_back(e.path);
    }
    return out;
}

} // namespace

TEST(PracticeBlock, DefaultsAreThePapers)
{
    const auto control = parse_practice_block(PracticeKind::control, json{{"domain", "sokoban"}}, "/b");
    ASSERT_TRUE(control.block) << (control.errors.empty() ? "" : control.errors[0].message);
    EXPECT_EQ(control.block->wins, 2);
    EXPECT_EQ(control.block->losses, 2);
    EXPECT_EQ(control.block->layout.width, clicker::learner::sokoban::raza_layout().width);
    EXPECT_EQ(control.block->layout.box_starts.size(), 9u);

    const auto feedback = parse_practice_block(PracticeKind::feedback, json{{"domain", "sokoban"}, {"method", "sfaa"}}, "/b");
    ASSERT_TRUE(feedback.block);
    EXPECT_EQ(feedback.block->method, PracticeMethod::sfaa);
    EXPECT_EQ(feedback.block->required_streak, 7);
    EXPECT_EQ(feedback.block->sequence_length, 50u);
    EXPECT_FALSE(feedback.block->sequence_seed);
}

TEST(PracticeBlock, ReadsEveryField)
{
    const json block{{"domain", "sokoban"},
                     {"method", "sfra"},
                     {"required_streak", 3},
                     {"sequence_length", 10},
                     {"sequence_seed", 77},
                     {"map", {"#####", "#.:G#", "#...#", "#####"}},
                     {"passed_text", "text/passed.md"},
                     {"retry_text", "text/retry.md"},
                     {"keys", {{"reward", "y"}, {"punish", "u"}}},
                     {"labels", {{"start", "Begin"}}}};
    const auto p = parse_practice_block(PracticeKind::feedback, block, "/b");
    ASSERT_TRUE(p.block) << p.errors[0].path << ": " << p.errors[0].message;
    EXPECT_EQ(p.block->required_streak, 3);
    EXPECT_EQ(p.block->sequence_length, 10u);
    EXPECT_EQ(p.block->sequence_seed, std::optional<std::uint64_t>(77));
    EXPECT_EQ(p.block->layout.width, 5);
    EXPECT_EQ(p.block->layout.goal, (clicker::learner::sokoban::Cell{3, 1}));
    EXPECT_EQ(p.block->passed_text, "text/passed.md");
    EXPECT_EQ(p.block->retry_text, "text/retry.md");
    EXPECT_EQ(p.block->keys["reward"], "y");
    EXPECT_EQ(p.block->labels["start"], "Begin");
}

TEST(PracticeBlock, EachMistakeNamesItsPath)
{
    using V = std::vector<std::string>;
    EXPECT_EQ(paths(parse_practice_block(PracticeKind::control, json{{"domain", "cleanup"}}, "/p/3/block")),
              V{"/p/3/block/domain"});
    EXPECT_EQ(paths(parse_practice_block(PracticeKind::control, json{{"domain", "sokoban"}, {"wins", 21}}, "/b")),
              V{"/b/wins"});
    EXPECT_EQ(paths(parse_practice_block(PracticeKind::control, json{{"domain", "sokoban"}, {"wins", 0}, {"losses", 0}}, "/b")),
              V{"/b/wins"});
    // A feedback field in a control block is a typo or a mix-up.
    EXPECT_EQ(paths(parse_practice_block(PracticeKind::control, json{{"domain", "sokoban"}, {"method", "sfra"}}, "/b")),
              V{"/b/method"});
    EXPECT_EQ(paths(parse_practice_block(PracticeKind::feedback, json{{"domain", "sokoban"}}, "/b")), V{"/b/method"});
    EXPECT_EQ(paths(parse_practice_block(PracticeKind::feedback,
                                         json{{"domain", "sokoban"}, {"method", "sfra"}, {"required_streak", "7"}}, "/b")),
              V{"/b/required_streak"});
    EXPECT_EQ(paths(parse_practice_block(PracticeKind::feedback,
                                         json{{"domain", "sokoban"}, {"method", "sfra"}, {"sequence_seed", -1}}, "/b")),
              V{"/b/sequence_seed"});
    EXPECT_EQ(paths(parse_practice_block(PracticeKind::feedback,
                                         json{{"domain", "sokoban"}, {"method", "sfra"}, {"keys", {{"reward", "n"}}}}, "/b")),
              V{"/b/keys"});
    // A map without a goal, and one without a box start.
    EXPECT_EQ(paths(parse_practice_block(PracticeKind::control, json{{"domain", "sokoban"}, {"map", {"#####", "#.:.#", "#####"}}}, "/b")),
              V{"/b/map"});
    EXPECT_EQ(paths(parse_practice_block(PracticeKind::control, json{{"domain", "sokoban"}, {"map", {"#####", "#..G#", "#####"}}}, "/b")),
              V{"/b/map"});
    EXPECT_EQ(paths(parse_practice_block(PracticeKind::control, json{{"domain", "sokoban"}, {"labels", {{"start", 1}}}}, "/b")),
              V{"/b/labels/start"});
    EXPECT_EQ(paths(parse_practice_block(PracticeKind::control, json::array(), "/b")), V{"/b"});
}

TEST(PracticeBlock, PhaseTypes)
{
    EXPECT_TRUE(is_practice_phase_type("practice_control"));
    EXPECT_TRUE(is_practice_phase_type("practice_feedback"));
    EXPECT_FALSE(is_practice_phase_type("training"));
    EXPECT_EQ(practice_kind("practice_feedback"), std::optional<PracticeKind>(PracticeKind::feedback));
}
