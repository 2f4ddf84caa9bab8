#include "learner/language/language_model.hpp"

#include "learner/cleanup/cleanup_world.hpp"
#include "learner/cleanup/goal_task.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

using namespace clicker::learner;
using namespace clicker::learner::language;

namespace {

//   8 #########
//   7 #ggg#bbb#     room0 red (bottom), room1 green (top left), room2 blue (top right)
//   6 #ggg#b1b#     two blocks; in the "lessons" state block0 = red bag in the red
//   5 #ggg#bbb#     room, block1 = blue chair in the blue room
//   4 ##+###A##     the agent stands in door0 (6, 4): in no room
//   3 #rrrrrrr#
//   2 #rr0rrrr#
//   1 #rrrrrrr#
//   0 #########
//     012345678
struct BlockSpec {
    const char* colour;
    const char* shape;
    int x;
    int y;
};

cleanup::Layout three_rooms(BlockSpec b0, BlockSpec b1)
{
    cleanup::Layout s;
    s.rooms = {{"room0", "red", {0, 8, 0, 4}}, {"room1", "green", {0, 4, 4, 8}}, {"room2", "blue", {4, 8, 4, 8}}};
    s.doors = {{"door0", {6, 6, 4, 4}}, {"door1", {2, 2, 4, 4}}};
    s.blocks = {{"block0", b0.colour, b0.shape, b0.x, b0.y}, {"block1", b1.colour, b1.shape, b1.x, b1.y}};
    s.agent.x = 6;
    s.agent.y = 4;
    s.width = 9;
    s.height = 9;
    return s;
}

cleanup::Layout training_state() { return three_rooms({"red", "bag", 3, 2}, {"blue", "chair", 6, 6}); }
// The same blocks, each in the room of the other's colour (so that a
// block's colour is not always its room's colour).
cleanup::Layout swapped_state() { return three_rooms({"red", "bag", 6, 6}, {"blue", "chair", 3, 2}); }
// A red chair and a blue bag, both in the green room: a combination never trained.
cleanup::Layout test_state() { return three_rooms({"red", "chair", 1, 6}, {"blue", "bag", 3, 6}); }

double p_of(const std::vector<TaskProbability>& d, const std::string& task)
{
    for (const TaskProbability& tp : d) {
        if (tp.task == task) {
            return tp.probability;
        }
    }
    ADD_FAILURE() << "no task " << task;
    return 0.0;
}

std::string argmax(const std::vector<TaskProbability>& d)
{
    return std::max_element(d.begin(), d.end(), [](const auto& a, const auto& b) {
               return a.probability < b.probability;
           })->task;
}

// A simulated trainer's block: the dog starts from its language prior and
// the trainer's feedback makes the meant task `evidence` times as likely as
// every other one (goal-directed SABL multiplies the prior by the feedback
// likelihood, which for a consistent trainer favours the meant task).
std::vector<TaskProbability> trained_posterior(const LanguageModel& m, const std::string& command,
                                               const cleanup::Layout& s, const std::string& meant, double evidence)
{
    std::vector<TaskProbability> post = m.prior(command, s);
    double sum = 0.0;
    for (TaskProbability& tp : post) {
        tp.probability *= tp.task == meant ? evidence : 1.0;
        sum += tp.probability;
    }
    for (TaskProbability& tp : post) {
        tp.probability /= sum;
    }
    return post;
}

} // namespace

TEST(LanguageModel, FreshModelGivesTheTaskModelPrior)
{
    const LanguageModel m;
    const std::vector<TaskProbability> p = m.prior("Take the blue bag to the red room", test_state());
    // 3 agentInRoom groundings (P = 1/2 * 1/3), 4 blockInRoom groundings (1/2 * 1/4).
    ASSERT_EQ(p.size(), 7U);
    EXPECT_NEAR(p_of(p, "agentInRoom(agent0, room0)"), 1.0 / 6.0, 1e-15);
    EXPECT_NEAR(p_of(p, "blockInRoom(block1, room0)"), 1.0 / 8.0, 1e-15);
    EXPECT_EQ(m.dataset().size(), 0U);
}

// The prior lists its tasks in cleanup::hypothesis_space order, so a caller
// can hand it to goal-directed SABL unchanged.
TEST(LanguageModel, PriorIsInHypothesisSpaceOrder)
{
    const cleanup::CleanupWorld world(test_state());
    const std::vector<cleanup::GoalTask> space = cleanup::hypothesis_space(world, world.start());
    const std::vector<TaskProbability> p = LanguageModel().prior("take the blue bag to the red room", test_state());
    ASSERT_EQ(p.size(), space.size());
    for (std::size_t k = 0; k < p.size(); ++k) {
        EXPECT_EQ(p[k].task, space[k].name());
    }
}

TEST(LanguageModel, SemanticSentenceWeightsFollowThePosterior)
{
    const LanguageModel m(LanguageModelOptions{10, 0.1, 0.0, 12});
    std::vector<TaskProbability> post = m.prior("x", training_state());
    const std::vector<WeightedSentence> ws = m.semantic_sentences(training_state(), post);
    const double total = std::accumulate(ws.begin(), ws.end(), 0.0,
                                         [](double a, const WeightedSentence& w) { return a + w.weight; });
    EXPECT_NEAR(total, 1.0, 1e-12);
    // The bare lifted sentences carry P(t) / |C(t)| summed over the groundings of each lifted task.
    for (const WeightedSentence& w : ws) {
        EXPECT_GT(w.weight, 0.0);
        EXPECT_TRUE(w.sentence[0] == "agentInRoom" || w.sentence[0] == "blockInRoom");
    }
}

TEST(LanguageModel, LearnRejectsAPosteriorOverOtherTasks)
{
    LanguageModel m;
    EXPECT_THROW(m.learn("move to the blue room", training_state(), {{"agentInRoom(agent0, room2)", 1.0}}),
                 std::invalid_argument);
    std::vector<TaskProbability> post = m.prior("move", training_state());
    post[0].task = "agentInRoom(agent0, room9)";
    EXPECT_THROW(m.learn("move to the blue room", training_state(), post), std::invalid_argument);
    EXPECT_EQ(m.dataset().size(), 0U);
    EXPECT_FALSE(m.learn(" ... ", training_state(), m.prior("", training_state())));
    EXPECT_THROW(LanguageModel(LanguageModelOptions{-1, 0.1, 5e-5, 12}), std::invalid_argument);
}

TEST(LanguageModel, SerialisationRoundTripsExactly)
{
    LanguageModel m;
    m.learn("Move to the blue room", training_state(),
            trained_posterior(m, "Move to the blue room", training_state(), "agentInRoom(agent0, room2)", 20.0));
    m.learn("take the red bag to the green room", training_state(),
            trained_posterior(m, "take the red bag to the green room", training_state(), "blockInRoom(block0, room1)",
                              20.0));
    const std::string text = m.serialise();
    const LanguageModel back = LanguageModel::deserialise(text);
    EXPECT_TRUE(back == m);
    EXPECT_EQ(back.serialise(), text);
    const auto a = m.prior("take the blue bag to the red room", test_state());
    const auto b = back.prior("take the blue bag to the red room", test_state());
    for (std::size_t k = 0; k < a.size(); ++k) {
        EXPECT_EQ(a[k].probability, b[k].probability);
    }
    EXPECT_THROW((void)LanguageModel::deserialise("{}"), std::invalid_argument);
    EXPECT_THROW((void)LanguageModel::deserialise("not json"), std::invalid_argument);
}

// A study's pre-training set, written by hand: no fitted parameters, only
// commands paired with the sentences they mean.
TEST(LanguageModel, PretrainedFromAHandWrittenDataset)
{
    const std::string text = R"({"format": "clicker-language-model/1",
        "options": {"em_iterations": 10, "pseudo_count": 0.1, "weight_threshold": 5e-5, "max_components": 12},
        "dataset": [
          {"command": ["go", "to", "the", "blue", "room"],
           "sentences": [{"tokens": ["agentInRoom", "agent", "room", "roomIsBlue", "room"], "weight": 1.0}]},
          {"command": ["go", "to", "the", "red", "room"],
           "sentences": [{"tokens": ["agentInRoom", "agent", "room", "roomIsRed", "room"], "weight": 1.0}]}]})";
    const LanguageModel m = LanguageModel::deserialise(text);
    EXPECT_EQ(m.dataset().size(), 2U);
    const LanguageModel same = LanguageModel::from_dataset(m.dataset());
    EXPECT_TRUE(same == m);
    const auto p = m.prior("Go to the blue room", training_state());
    EXPECT_EQ(argmax(p), "agentInRoom(agent0, room2)");
    EXPECT_GT(p_of(p, "agentInRoom(agent0, room2)"), 2.0 / 6.0); // untrained: 1/6
}

// The seed's "purple chair to the green room" example: words seen only in
// other combinations generalise to a new one. The lessons never put "blue"
// with "bag"; the test asks for the blue bag while a red chair stands by.
TEST(LanguageModel, NovelCommandGetsItsTrueTask)
{
    const std::vector<std::pair<std::string, std::string>> lessons = {
        {"move to the blue room", "agentInRoom(agent0, room2)"},
        {"move to the red room", "agentInRoom(agent0, room0)"},
        {"move to the green room", "agentInRoom(agent0, room1)"},
        {"take the red bag to the green room", "blockInRoom(block0, room1)"},
        {"take the blue chair to the green room", "blockInRoom(block1, room1)"},
        {"take the blue chair to the red room", "blockInRoom(block1, room0)"},
        {"take the red bag to the blue room", "blockInRoom(block0, room2)"},
    };
    const std::string novel = "take the blue bag to the red room";
    const std::string meant = "blockInRoom(block1, room0)";

    LanguageModel m;
    const std::vector<TaskProbability> before = m.prior(novel, test_state());
    EXPECT_NEAR(p_of(before, meant), 1.0 / 8.0, 1e-15); // a fresh dog cannot tell the block tasks apart
    for (int round = 0; round < 2; ++round) {
        for (const cleanup::Layout& s : {training_state(), swapped_state()}) {
            for (const auto& [command, task] : lessons) {
                const auto prior = m.prior(command, s);
                if (std::none_of(prior.begin(), prior.end(), [&](const auto& tp) { return tp.task == task; })) {
                    continue; // already done in this state
                }
                m.learn(command, s, trained_posterior(m, command, s, task, 20.0));
            }
        }
    }
    // The lessons themselves are understood.
    for (const auto& [command, task] : lessons) {
        EXPECT_EQ(argmax(m.prior(command, training_state())), task) << command;
    }
    const std::vector<TaskProbability> after = m.prior(novel, test_state());
    EXPECT_EQ(argmax(after), meant);
    EXPECT_GT(p_of(after, meant), 2.0 * p_of(before, meant));
}
