// The chase task and Sokoban through the same session, in virtual time, with
// the real protocol text and a real SQLite file: their wire formats, the
// scoring columns of migration 0005, action suggestions (credited to the
// agent's next action), and rebuilding each domain from its stored rows.
#include "scripted_page.hpp"

#include "learner/sokoban/raza_layout.hpp"
#include "learner/sokoban/world.hpp"

namespace {

using namespace clicker;
using nlohmann::json;
using std::chrono::milliseconds;
using clicker::testing::ScriptedPage;
using DomainsTest = clicker::testing::SessionTest;

json chase_block(const json& learner, const json& stop)
{
    return {{"domain", "chase"},
            {"chase_sprites", "robot_battery"},
            {"learner", learner},
            {"speed", {{"model", "fixed"}, {"interval_ms", 1000}}},
            {"stop", stop}};
}

json sokoban_block(const std::string& type, int max_steps)
{
    return {{"domain", "sokoban"},
            {"learner", {{"type", type}, {"alpha", 0.5}, {"gamma", 0.9}, {"epsilon", 0.1}}},
            {"speed", {{"model", "fixed"}, {"interval_ms", 2000}}},
            {"input", type == "q_sfaa" ? "action" : "feedback"},
            {"stop", {{"max_steps", max_steps}}}};
}

// A chase trainer who rewards chasing the object away and punishes the rest, 300 ms after each step.
void attach_chase_oracle(ScriptedPage& page)
{
    page.on_step = [&page](const json& m) {
        const bool right = m["observed"]["edge"] == m["action"];
        page.press_after(milliseconds(300), m["index"].get<std::int64_t>(), right ? 1 : -1);
    };
}

learner::StateId sokoban_state(const learner::sokoban::World& w, const json& positions)
{
    return w.state({positions["agent"]["x"].get<int>(), positions["agent"]["y"].get<int>()},
                   {positions["box"]["x"].get<int>(), positions["box"]["y"].get<int>()});
}

// A Sokoban trainer who suggests, 300 ms after each step, the first optimal
// move from the state on screen ("north", out of habit, in a terminal state).
void attach_sokoban_suggester(ScriptedPage& page)
{
    auto world = std::make_shared<learner::sokoban::World>(learner::sokoban::raza_layout());
    page.on_step = [&page, world](const json& m) {
        const auto s = sokoban_state(*world, m["state"]);
        const auto best = world->is_terminal(s) ? learner::sokoban::action::north : world->optimal_actions(s).front();
        page.suggest_after(milliseconds(300), m["index"].get<std::int64_t>(),
                           std::string(learner::sokoban::action_name(best)));
    };
}

TEST_F(DomainsTest, ChaseSablLearnsTheTargetPolicyAndScoresEveryPress)
{
    session::VirtualScheduler s;
    auto page = std::make_shared<ScriptedPage>(s);
    const json strategy = {{"name", "balanced"}, {"mu_plus", 0.1}, {"mu_minus", 0.1}, {"epsilon", 0.05}, {"prior", 1.0}};
    auto session = make_session(
        chase_block({{"type", "contextual_sabl"}, {"strategies", {strategy}}}, {{"learned", true}, {"max_steps", 400}}), s);
    page->session = session;
    attach_chase_oracle(*page);
    session->start();
    session->attach(page);
    s.run();
    const auto snap = session->snapshot();
    ASSERT_TRUE(snap.ended);
    EXPECT_EQ(snap.stop_reason, "learned");
    for (const auto& a : snap.beliefs["policy"]) {
        EXPECT_FALSE(a.is_null());
    }
    // The learned policy is "run toward the edge it comes from": o = 3 * edge + point.
    const std::vector<std::string> edges{"north", "south", "east", "west"};
    for (std::size_t o = 0; o < 12; ++o) {
        EXPECT_EQ(snap.beliefs["policy"][o], edges[o / 3]);
    }
    const auto welcome = page->of_type("welcome").at(0);
    EXPECT_EQ(welcome["environment"]["domain"], "chase");
    EXPECT_EQ(welcome["environment"]["sprites"], "robot_battery");
    EXPECT_EQ(welcome["environment"]["points_per_edge"], 3);
    EXPECT_TRUE(welcome["state"]["arrival"].contains("edge"));
    // Each step's `observed` is the arrival the previous message announced.
    json announced = welcome["state"];
    for (const auto& step : page->of_type("step")) {
        EXPECT_EQ(step["observed"], announced["arrival"]);
        EXPECT_EQ(step["outcome"], step["observed"]["edge"] == step["action"] ? "chased_away" : "entered");
        announced = step["state"];
    }
    auto d = db();
    SQLite::Statement q(d, "SELECT s.state_before, s.action, s.optimal, f.value, f.correct FROM training_steps s "
                           "JOIN training_feedback f ON f.session_id = s.session_id AND f.credited_step = s.step_index");
    int rows = 0;
    while (q.executeStep()) {
        const auto o = std::stoul(q.getColumn(0).getString());
        const bool optimal = q.getColumn(1).getString() == edges[o / 3];
        EXPECT_EQ(q.getColumn(2).getInt(), optimal ? 1 : 0);
        // The oracle is always right.
        EXPECT_EQ(q.getColumn(3).getInt(), optimal ? 1 : -1);
        EXPECT_EQ(q.getColumn(4).getInt(), 1);
        ++rows;
    }
    EXPECT_EQ(rows, snap.completed_steps);
    SQLite::Statement r(d, "SELECT stop_reason, json_extract(summary, '$.chased_away') + "
                           "json_extract(summary, '$.entered'), json_extract(summary, '$.accuracy') FROM training_sessions");
    ASSERT_TRUE(r.executeStep());
    EXPECT_EQ(r.getColumn(0).getString(), "learned");
    EXPECT_EQ(r.getColumn(1).getInt64(), snap.completed_steps);
    EXPECT_EQ(r.getColumn(2).getDouble(), 1.0); // learned: all 12 arrivals chased away (the bonus rule's metric)
}

TEST_F(DomainsTest, SokobanSuggestionsAreComparedWithTheNextActionAndCreditedAsOmega)
{
    session::VirtualScheduler s;
    auto page = std::make_shared<ScriptedPage>(s);
    auto session = make_session(sokoban_block("q_sfaa", 120), s);
    page->session = session;
    attach_sokoban_suggester(*page);
    session->start();
    session->attach(page);
    s.run();
    const auto snap = session->snapshot();
    ASSERT_TRUE(snap.ended);
    EXPECT_EQ(snap.stop_reason, "step_limit");
    const auto welcome = page->of_type("welcome").at(0);
    EXPECT_EQ(welcome["environment"]["domain"], "sokoban");
    EXPECT_EQ(welcome["environment"]["width"], 7); // Raza's 23 free cells inside a border
    EXPECT_EQ(welcome["environment"]["height"], 7);
    EXPECT_EQ(welcome["environment"]["walls"].size(), 49U - 23U);
    EXPECT_EQ(welcome["environment"]["goal"], json({{"x", 5}, {"y", 5}}));
    EXPECT_EQ(welcome["block"]["input"], "action");
    const auto steps = page->of_type("step");
    ASSERT_EQ(steps.size(), 120U);
    const learner::sokoban::World world(learner::sokoban::raza_layout());
    // Episodes: a terminal state is followed by exactly one exit step, whose
    // episode_end names the terminal positions and whose state is a new start.
    int episodes = 0;
    for (std::size_t k = 0; k + 1 < steps.size(); ++k) {
        const bool terminal = world.is_terminal(sokoban_state(world, steps[k]["state"]));
        EXPECT_EQ(steps[k + 1]["action"] == "exit", terminal);
        if (terminal) {
            EXPECT_EQ(steps[k + 1]["episode_end"]["final"], steps[k]["state"]);
            EXPECT_EQ(steps[k + 1]["episode_end"]["outcome"],
                      world.status(sokoban_state(world, steps[k]["state"])) == learner::sokoban::Status::win ? "win"
                                                                                                            : "loss");
            EXPECT_FALSE(world.is_terminal(sokoban_state(world, steps[k + 1]["state"])));
            ++episodes;
        } else {
            EXPECT_TRUE(steps[k + 1]["episode_end"].is_null());
        }
    }
    EXPECT_GT(episodes, 0);
    auto d = db();
    // Every suggestion is for the step after the one shown; matched and the
    // step's credited value follow Raza's Omega; correct = optimal in the state shown.
    SQLite::Statement q(d, "SELECT g.shown_step, g.credited_step, g.action, g.matched, g.correct, s.action, "
                           "s.credited_value, s.state_before FROM training_suggestions g JOIN training_steps s ON "
                           "s.session_id = g.session_id AND s.step_index = g.credited_step ORDER BY g.client_seq");
    int rows = 0;
    int matched = 0;
    int on_terminal = 0;
    while (q.executeStep()) {
        EXPECT_EQ(q.getColumn(1).getInt64(), q.getColumn(0).getInt64() + 1);
        ++rows;
        if (q.getColumn(5).getString() == "exit") {
            // Suggested while a terminal state was on screen: stored, not credited.
            EXPECT_EQ(q.getColumn(3).getInt(), 0);
            EXPECT_TRUE(q.getColumn(4).isNull());
            EXPECT_EQ(q.getColumn(6).getInt(), 0);
            ++on_terminal;
            continue;
        }
        const bool same = q.getColumn(2).getString() == q.getColumn(5).getString();
        EXPECT_EQ(q.getColumn(3).getInt(), same ? 1 : 0);
        EXPECT_EQ(q.getColumn(6).getInt(), same ? 1 : -1);
        EXPECT_EQ(q.getColumn(4).getInt(), 1); // the suggester only suggests optimal moves
        const auto before = static_cast<learner::StateId>(std::stoul(q.getColumn(7).getString()));
        EXPECT_TRUE(world.is_optimal(before, *[&] {
            for (learner::ActionId a = 0; a < 4; ++a) {
                if (learner::sokoban::action_name(a) == q.getColumn(2).getString()) {
                    return std::optional<learner::ActionId>(a);
                }
            }
            return std::optional<learner::ActionId>();
        }()));
        matched += same ? 1 : 0;
    }
    EXPECT_GT(rows, 60);
    EXPECT_EQ(on_terminal, episodes); // one per terminal state shown (each followed by its exit step)
    EXPECT_GT(matched, 0);
    EXPECT_EQ(page->of_type("ack").size(), static_cast<std::size_t>(rows + 1)); // the last one is for step 120
    // Steps without a suggestion are credited 0; exit steps are not scored.
    SQLite::Statement z(d, "SELECT count(*) FROM training_steps s WHERE credited_value <> 0 AND NOT EXISTS (SELECT 1 "
                           "FROM training_suggestions g WHERE g.credited_step = s.step_index)");
    ASSERT_TRUE(z.executeStep());
    EXPECT_EQ(z.getColumn(0).getInt(), 0);
    SQLite::Statement e(d, "SELECT count(*) FROM training_steps WHERE action = 'exit' AND optimal IS NOT NULL");
    ASSERT_TRUE(e.executeStep());
    EXPECT_EQ(e.getColumn(0).getInt(), 0);
}

TEST_F(DomainsTest, FeedbackIsRefusedInAnActionBlockAndSuggestionsInAFeedbackBlock)
{
    session::VirtualScheduler s;
    auto page = std::make_shared<ScriptedPage>(s);
    auto session = make_session(sokoban_block("q_sfaa", 3), s);
    page->session = session;
    session->start();
    session->attach(page);
    s.run(s.now() + milliseconds(100));
    page->press_after(milliseconds(0), 0, 1);
    page->suggest_after(milliseconds(0), 0, "jump");
    s.run();
    EXPECT_EQ(page->of_type("error").size(), 2U);
    EXPECT_EQ(page->of_type("ack").size(), 0U);
    EXPECT_EQ(session->snapshot().credited, (std::vector<int>{0, 0, 0}));
}

// Runs a block for `run_for` of virtual time with a trainer, drops the
// session as a kill -9 would, rebuilds it from the stored rows, and checks
// the rebuilt learner is the same, then lets both finish and compares.
void expect_rebuild_matches(DomainsTest& t, const json& block, const std::function<void(ScriptedPage&)>& trainer,
                            std::chrono::seconds run_for)
{
    session::SessionSnapshot before;
    {
        session::VirtualScheduler s;
        auto page = std::make_shared<ScriptedPage>(s);
        auto session = t.make_session(block, s);
        page->session = session;
        trainer(*page);
        session->start();
        session->attach(page);
        s.run(s.now() + run_for);
        before = session->snapshot();
        ASSERT_FALSE(before.ended);
        ASSERT_GE(before.completed_steps, 3);
        page->on_step = nullptr;
        session->detach(page.get());
        s.run(s.now());
    }
    session::VirtualScheduler s2;
    auto page = std::make_shared<ScriptedPage>(s2);
    auto rebuilt = t.make_session(block, s2);
    page->session = rebuilt;
    rebuilt->start();
    s2.run(s2.now());
    const auto after = rebuilt->snapshot();
    EXPECT_EQ(after.session_id, before.session_id);
    EXPECT_EQ(after.completed_steps, before.completed_steps);
    EXPECT_EQ(after.actions, before.actions);
    EXPECT_EQ(after.credited, before.credited);
    // It continues: the next step is the one after the last committed one.
    // Compare the learners there: with action input the open step was
    // already credited when it was taken (its suggestions came before it),
    // and the rebuilt session takes it again in the same way.
    rebuilt->attach(page);
    s2.run(s2.now());
    const auto steps = page->of_type("step");
    ASSERT_FALSE(steps.empty());
    EXPECT_EQ(steps[0]["index"], before.completed_steps);
    const auto resumed = rebuilt->snapshot();
    EXPECT_TRUE(resumed.learner_state == before.learner_state); // bit-identical learner (not printed: large)
    EXPECT_TRUE(resumed.beliefs == before.beliefs);
    page->session.reset();
    rebuilt->detach(page.get());
    s2.run(s2.now());
}

TEST_F(DomainsTest, ARebuiltChaseSessionHasTheSameLearner)
{
    for (const char* type : {"isabl", "m0", "m+0", "tamer", "coach"}) {
        SCOPED_TRACE(type);
        expect_rebuild_matches(*this, chase_block({{"type", type}, {"epsilon", 0.2}}, {{"max_steps", 100}}),
                               attach_chase_oracle, std::chrono::seconds(7));
        writer_->stop();
        std::filesystem::remove_all(dir_);
        dir_ = clicker::testing::fresh_temp_dir(std::string("session-") + type);
        writer_ = std::make_unique<storage::Writer>(dir_ / "db.sqlite", 10000);
    }
}

TEST_F(DomainsTest, ARebuiltSokobanSessionHasTheSameQTable)
{
    expect_rebuild_matches(*this, sokoban_block("q_sfaa", 200), attach_sokoban_suggester, std::chrono::seconds(41));
}

TEST_F(DomainsTest, ARebuiltSokobanRewardSessionHasTheSameQTable)
{
    // Rewards every move that keeps the box off the bottom row, punishes the rest.
    auto trainer = [](ScriptedPage& page) {
        page.on_step = [&page](const json& m) {
            const bool good = m["state"]["box"]["y"].get<int>() < 4;
            page.press_after(milliseconds(500), m["index"].get<std::int64_t>(), good ? 1 : -1);
        };
    };
    expect_rebuild_matches(*this, sokoban_block("q_sfra", 200), trainer, std::chrono::seconds(31));
}

} // namespace
