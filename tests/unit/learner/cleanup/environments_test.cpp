// The four 2015 environments (tests/fixtures/lambdas-2015/environments.json)
// and every logged transition of the fixture sessions.

#include "episode_reader.hpp"

#include "learner/cleanup/ascii_map.hpp"
#include "learner/cleanup/goal_task.hpp"
#include "learner/cleanup/layout_json.hpp"
#include "learner/cleanup/state_space.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <set>

namespace clicker::learner::cleanup {
namespace {

const std::filesystem::path fixtures = std::filesystem::path(CLICKER_FIXTURES_DIR) / "lambdas-2015";

std::vector<Environment> environments() { return load_environments(fixtures / "environments.json"); }

TEST(CleanupEnvironments, LoadsTheFourStudyLayouts)
{
    const auto envs = environments();
    ASSERT_EQ(envs.size(), 4U);
    EXPECT_EQ(envs[0].command, "Move to the blue room");
    EXPECT_EQ(envs[0].layout.width, 9);
    EXPECT_EQ(envs[0].layout.height, 9);
    EXPECT_EQ(envs[2].layout.width, 12);
    EXPECT_EQ(envs[2].layout.height, 13);
    EXPECT_EQ(envs[2].layout.blocks.size(), 2U);
    EXPECT_EQ(envs[2].layout.blocks[0].shape, "bag");
    EXPECT_EQ(envs[3].layout.blocks[0].color, "blue");
    EXPECT_EQ(envs[3].layout.rooms[3].color, "magenta");
    EXPECT_EQ(envs[1].layout.agent.direction, Direction::south);
}

TEST(CleanupEnvironments, MapsMatchTheFixtureReadme)
{
    const auto envs = environments();
    const CleanupWorld blue(envs[0].layout);
    EXPECT_EQ(to_ascii(blue, blue.start()), (std::vector<std::string>{
                                                "#########", "#ggg#bbb#", "#ggg#bbb#", "#ggg#bbb#", "##+###+##",
                                                "#rrrrrrr#", "#rrrArrr#", "#rrrrrrr#", "#########"}));
    const CleanupWorld chair(envs[3].layout);
    EXPECT_EQ(to_ascii(chair, chair.start()),
              (std::vector<std::string>{"#########", "#mmmmmmm#", "#mmmmmmm#", "#mmmmmmm#", "##+###+##",
                                        "#ggg#bbb#", "#ggg#bbb#", "##+###+##", "#rrr0rrr#", "#rrrArrr#",
                                        "#########"}));
}

TEST(CleanupEnvironments, HypothesisSpaceIsTheLoggedSet)
{
    for (const Environment& env : environments()) {
        const CleanupWorld world(env.layout);
        const auto tasks = hypothesis_space(world, world.start());
        std::set<std::string> ours;
        for (const GoalTask& t : tasks) {
            EXPECT_FALSE(t.satisfied(world, world.start())) << t.name();
            ours.insert(t.name());
        }
        const std::set<std::string> logged(env.task_hypotheses.begin(), env.task_hypotheses.end());
        EXPECT_EQ(ours, logged) << env.command;
        EXPECT_EQ(tasks.size(), env.task_hypotheses.size());
        EXPECT_EQ(ours.count(env.true_task), 1U) << env.command;
        for (const std::string& name : env.task_hypotheses) {
            EXPECT_EQ(GoalTask::parse(env.layout, name).name(), name);
        }
    }
}

TEST(CleanupEnvironments, StateSpaceSizes)
{
    const auto envs = environments();
    // Agent-only environments: one state per walkable cell.
    // Blue: red 7x3 + green 3x3 + blue 3x3 + 2 doors = 41.
    EXPECT_EQ(StateSpace(CleanupWorld(envs[0].layout)).size(), 41U);
    // Yellow: red 3x7 + blue 2x7 + yellow 2x7 + 2 doors = 51.
    EXPECT_EQ(StateSpace(CleanupWorld(envs[1].layout)).size(), 51U);
    // Blue chair: 51 walkable cells; the chair can be pulled or pushed onto
    // every one of them, so every ordered pair of distinct cells: 51 * 50.
    const StateSpace chair(CleanupWorld(envs[3].layout));
    EXPECT_EQ(chair.size(), 51U * 50U);
    for (StateId s = 0; s < chair.size(); ++s) {
        ASSERT_EQ(chair.find(chair.positions(s)), s);
    }
    // Red bag: blue 3x7 + red 2x7 + yellow 3x7 + magenta 10x3 + 4 doors = 90
    // walkable cells, and again every arrangement of agent and two blocks
    // on distinct cells is reachable: 90 * 89 * 88.
    const StateSpace bag(CleanupWorld(envs[2].layout));
    EXPECT_EQ(bag.size(), 90U * 89U * 88U);
}

TEST(CleanupEnvironments, TaskParsingErrors)
{
    const Layout l = environments()[2].layout;
    EXPECT_THROW((void)GoalTask::parse(l, "agentInRoom(agent1, room0)"), std::invalid_argument);
    EXPECT_THROW((void)GoalTask::parse(l, "blockInRoom(block7, room0)"), std::invalid_argument);
    EXPECT_THROW((void)GoalTask::parse(l, "blockInRoom(block0, room9)"), std::invalid_argument);
    EXPECT_THROW((void)GoalTask::parse(l, "touching(block0, room0)"), std::invalid_argument);
    EXPECT_THROW((void)GoalTask::parse(l, "agentInRoom agent0 room0"), std::invalid_argument);
    const GoalTask both = GoalTask::parse(l, "agentInRoom(agent0, room0) & blockInRoom(block1, room3)");
    ASSERT_EQ(both.literals().size(), 2U);
    EXPECT_EQ(both.literals()[1], (Literal{Predicate::block_in_room, 1, 3}));
    EXPECT_EQ(both.name(), "agentInRoom(agent0, room0) & blockInRoom(block1, room3)");
    // block1 starts in room3 (magenta), so the conjunction needs the agent in room0.
    const CleanupWorld world(l);
    Positions p = world.start();
    EXPECT_FALSE(both.satisfied(world, p));
    p.agent_x = 2;
    p.agent_y = 2;
    EXPECT_TRUE(both.satisfied(world, p));
}

TEST(CleanupLayoutJson, ReportsBadData)
{
    const std::string good = R"({"rooms":[{"name":"room0","color":"red","left":0,"right":4,"bottom":0,"top":4}],
        "doors":[],"blocks":[],"agent":{"name":"agent0","x":2,"y":2,"direction":"north"}})";
    const Layout l = parse_layout(good);
    EXPECT_EQ(l.width, 5);
    EXPECT_EQ(l.height, 5);
    EXPECT_EQ(l.agent.direction, Direction::north);

    const auto message_of = [](const std::string& text) {
        try {
            (void)parse_layout(text);
        } catch (const std::invalid_argument& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_NE(message_of("{").find("not valid JSON"), std::string::npos);
    EXPECT_NE(message_of(R"({"doors":[],"blocks":[],"agent":{}})").find("missing field 'rooms'"),
              std::string::npos);
    std::string bad = good;
    bad.replace(bad.find("\"left\":0"), 8, "\"left\":\"0\"");
    EXPECT_NE(message_of(bad).find("rooms[0].left: expected an integer"), std::string::npos) << message_of(bad);
    bad = good;
    bad.replace(bad.find("north"), 5, "up");
    EXPECT_NE(message_of(bad).find("unknown direction"), std::string::npos);
    bad = good;
    bad.replace(bad.find("\"x\":2"), 5, "\"x\":0");
    EXPECT_NE(message_of(bad).find("not on a free cell"), std::string::npos) << message_of(bad);
    EXPECT_THROW((void)parse_environments(R"({"environments": 3})"), std::invalid_argument);
    EXPECT_THROW((void)load_environments(fixtures / "missing.json"), std::invalid_argument);
}

TEST(CleanupReplay, EveryLoggedTransitionOfTheFixtureSessions)
{
    std::size_t episodes = 0;
    std::size_t transitions = 0;
    std::size_t pulls = 0;
    std::vector<std::filesystem::path> files;
    for (const auto& session : std::filesystem::directory_iterator(fixtures / "sessions")) {
        for (const auto& f : std::filesystem::directory_iterator(session.path())) {
            if (f.path().extension() == ".episode") {
                files.push_back(f.path());
            }
        }
    }
    std::sort(files.begin(), files.end());
    for (const auto& file : files) {
        const auto ep = testing::read_episode(file.string());
        ++episodes;
        const CleanupWorld world(ep.states.front().layout);
        for (std::size_t i = 0; i < ep.actions.size(); ++i) {
            const auto a = parse_action(ep.actions[i]);
            ASSERT_TRUE(a.has_value()) << ep.actions[i];
            const Positions& before = ep.states[i].positions;
            ASSERT_TRUE(world.applicable(before, *a)) << file << " step " << i;
            EXPECT_EQ(world.apply(before, *a), ep.states[i + 1].positions)
                << file << " step " << i << " action " << ep.actions[i];
            ++transitions;
            pulls += *a == id(Action::pull) ? 1 : 0;
        }
    }
    EXPECT_EQ(episodes, 22U);
    EXPECT_EQ(transitions, 268U); // 290 logged states - 22 episodes
    EXPECT_GT(pulls, 0U);
    std::cout << "replayed " << transitions << " transitions (" << pulls << " pulls) of " << episodes
              << " episodes\n";
}

} // namespace
} // namespace clicker::learner::cleanup
