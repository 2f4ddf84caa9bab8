// The step loop in virtual time, through the real protocol text, with a real
// SQLite file: LAMBDAS attribution, speed-model intervals, pauses, reconnects
// and rebuilding a session from its stored rows.
#include "scripted_page.hpp"

#include "learner/planning/environment_plans.hpp"

#include <cmath>

namespace {

using namespace clicker;
using nlohmann::json;
using std::chrono::milliseconds;
using clicker::testing::ScriptedPage;
using clicker::testing::scripted_block;
using clicker::testing::resources;
using TrainingSessionTest = clicker::testing::SessionTest;

json sabl_block(const std::string& environment)
{
    return {{"domain", "cleanup"},
            {"environment", environment},
            {"learner", {{"type", "goal_sabl"}}},
            {"speed", {{"model", "linear"}, {"theta_f_ms", 500}, {"theta_s_ms", 2000}}},
            {"stop", {{"learned", true}, {"max_steps", 300}}}};
}

TEST_F(TrainingSessionTest, CreditsTheLastPressInEachWindow)
{
    session::VirtualScheduler s;
    auto page = std::make_shared<ScriptedPage>(s);
    auto session = make_session(scripted_block(1000, 4), s);
    page->session = session;
    page->on_step = [&](const json& m) {
        const auto k = m["index"].get<std::int64_t>();
        if (k == 0) { // early and late in the window: the last one counts
            page->press_after(milliseconds(10), 0, 1);
            page->press_after(milliseconds(990), 0, -1);
        }
        // step 1: none
        if (k == 2) { // shown step 2 but arrives after its window: belongs to step 3
            page->press_after(milliseconds(1001), 2, 1);
        }
    };
    session->start();
    session->attach(page);
    s.run();
    const auto snap = session->snapshot();
    ASSERT_TRUE(snap.ended);
    EXPECT_EQ(snap.stop_reason, "step_limit");
    EXPECT_EQ(snap.credited, (std::vector<int>{-1, 0, 0, 1}));
    EXPECT_EQ(page->of_type("ack").size(), 3U); // every press stored and acknowledged
    auto d = db();
    SQLite::Statement q(d, "SELECT shown_step, credited_step FROM training_feedback ORDER BY client_seq");
    std::vector<std::pair<int, int>> rows;
    while (q.executeStep()) {
        rows.emplace_back(q.getColumn(0).getInt(), q.getColumn(1).getInt());
    }
    EXPECT_EQ(rows, (std::vector<std::pair<int, int>>{{0, 0}, {0, 0}, {2, 3}}));
    EXPECT_EQ(page->of_type("ended").size(), 1U);
    EXPECT_EQ(page->closed_with, session::close_code::ended);
}

TEST_F(TrainingSessionTest, DeadlinesAreAbsoluteAndPausesFreezeTheWindow)
{
    session::VirtualScheduler s;
    auto [page, session] = start_attached(scripted_block(500, 3), s);
    s.advance_to(s.now() + milliseconds(200)); // inside step 0's window
    page->reply({{"v", 1}, {"type", "pause"}, {"reason", "hidden"}, {"t", 1.0}});
    s.advance_to(s.now() + std::chrono::seconds(30));
    EXPECT_EQ(page->of_type("step").size(), 1U); // nothing advanced while hidden
    page->reply({{"v", 1}, {"type", "resume"}, {"t", 2.0}});
    s.run();
    ASSERT_TRUE(session->snapshot().ended);
    auto d = db();
    SQLite::Statement q(d, "SELECT scheduled_us, closed_us, paused_us, interval_ms FROM training_steps ORDER BY step_index");
    std::vector<std::array<std::int64_t, 3>> rows;
    while (q.executeStep()) {
        rows.push_back({q.getColumn(0).getInt64(), q.getColumn(1).getInt64(), q.getColumn(2).getInt64()});
        EXPECT_EQ(q.getColumn(3).getDouble(), 500.0);
    }
    ASSERT_EQ(rows.size(), 3U);
    EXPECT_EQ(rows[0][2], 30'000'000); // the pause, to the microsecond
    EXPECT_EQ(rows[0][1] - rows[0][0], 500'000 + 30'000'000);
    EXPECT_EQ(rows[1][0], rows[0][1]); // the next step is due when the window closed
    EXPECT_EQ(rows[2][0] - rows[1][0], 500'000);
    SQLite::Statement p(d, "SELECT duration_us, reason FROM training_pauses");
    ASSERT_TRUE(p.executeStep());
    EXPECT_EQ(p.getColumn(0).getInt64(), 30'000'000);
    EXPECT_EQ(p.getColumn(1).getString(), "hidden");
}

// A clock that moves between any two readings, by a little more each time,
// as a busy real machine's does: a span measured from two separate readings
// then differs from one measured from two others.
class CreepingClock final : public session::Scheduler {
public:
    explicit CreepingClock(session::VirtualScheduler& inner) : inner_(inner) {}
    [[nodiscard]] session::SteadyTime now() const override
    {
        creep_ += std::chrono::microseconds(++readings_);
        return inner_.now() + creep_;
    }
    [[nodiscard]] std::int64_t wall_now_us() const override { return inner_.wall_now_us(); }
    void post(std::function<void()> fn) override { inner_.post(std::move(fn)); }
    [[nodiscard]] std::unique_ptr<session::Timer> make_timer() override { return inner_.make_timer(); }
    [[nodiscard]] Hold hold() override { return inner_.hold(); }
    void post_held(Hold h, std::function<void()> fn) override { inner_.post_held(h, std::move(fn)); }

private:
    session::VirtualScheduler& inner_;
    mutable std::int64_t readings_ = 0;
    mutable std::chrono::microseconds creep_{0};
};

TEST_F(TrainingSessionTest, APauseAndItsWindowRecordTheSameSpan)
{
    session::VirtualScheduler s;
    auto page = std::make_shared<ScriptedPage>(s);
    auto session = make_session(scripted_block(500, 2), s, std::make_shared<CreepingClock>(s));
    page->session = session;
    session->start();
    session->attach(page);
    s.advance_to(s.now() + milliseconds(200));
    page->reply({{"v", 1}, {"type", "pause"}, {"reason", "hidden"}, {"t", 1.0}});
    s.advance_to(s.now() + std::chrono::seconds(3));
    page->reply({{"v", 1}, {"type", "resume"}, {"t", 2.0}});
    s.run();
    ASSERT_TRUE(session->snapshot().ended);
    auto d = db();
    SQLite::Statement p(d, "SELECT p.started_us, p.ended_us, p.duration_us, s.paused_us FROM training_pauses p "
                           "JOIN training_steps s ON s.session_id = p.session_id AND s.step_index = p.step_index");
    ASSERT_TRUE(p.executeStep());
    const std::int64_t duration = p.getColumn(2).getInt64();
    EXPECT_GE(duration, 3'000'000);
    EXPECT_EQ(p.getColumn(1).getInt64() - p.getColumn(0).getInt64(), duration);
    EXPECT_EQ(p.getColumn(3).getInt64(), duration);
}

// A trainer who rewards actions that are optimal for the true task and
// punishes the rest, pressing 300 ms after each step.
void attach_oracle(ScriptedPage& page, const learner::cleanup::Environment& env)
{
    auto plans = std::make_shared<learner::planning::EnvironmentPlans>(env.layout, std::vector<std::string>{env.true_task});
    auto world = std::make_shared<learner::cleanup::CleanupWorld>(env.layout);
    auto positions = std::make_shared<learner::cleanup::Positions>(world->start());
    page.on_step = [&page, plans, world, positions](const json& m) {
        const auto s = plans->space()->find(*positions).value();
        const auto a = learner::cleanup::parse_action(m["action"].get<std::string>()).value();
        const auto optimal = plans->planner(0)->optimal_actions(s);
        const bool right = std::find(optimal.begin(), optimal.end(), a) != optimal.end();
        *positions = world->apply(*positions, a);
        page.press_after(milliseconds(300), m["index"].get<std::int64_t>(), right ? 1 : -1);
    };
}

TEST_F(TrainingSessionTest, SablLearnsTheTaskAndItsIntervalsFollowTheSpeedModel)
{
    const auto& env = *resources().environment("Move the blue chair to the purple room");
    session::VirtualScheduler s;
    auto page = std::make_shared<ScriptedPage>(s);
    auto session = make_session(sabl_block(env.command), s);
    page->session = session;
    attach_oracle(*page, env);
    session->start();
    session->attach(page);
    s.run();
    const auto snap = session->snapshot();
    ASSERT_TRUE(snap.ended);
    EXPECT_EQ(snap.stop_reason, "learned");
    EXPECT_GT(snap.beliefs[env.true_task].get<double>(), 0.5);
    learner::speed::SpeedModel model;
    model.kind = learner::speed::SpeedKind::linear;
    auto d = db();
    SQLite::Statement q(d, "SELECT entropy, interval_ms, scheduled_us, closed_us FROM training_steps ORDER BY step_index");
    int n = 0;
    std::int64_t previous_close = -1;
    while (q.executeStep()) {
        const double h = q.getColumn(0).getDouble();
        const double expected_ms = std::llround(model.interval_seconds(h) * 1e6) / 1000.0;
        EXPECT_EQ(q.getColumn(1).getDouble(), expected_ms);
        EXPECT_EQ(q.getColumn(3).getInt64() - q.getColumn(2).getInt64(), std::llround(expected_ms * 1000.0));
        if (previous_close >= 0) {
            EXPECT_EQ(q.getColumn(2).getInt64(), previous_close);
        }
        previous_close = q.getColumn(3).getInt64();
        ++n;
    }
    EXPECT_EQ(n, snap.completed_steps);
    EXPECT_GT(n, 1);
}

TEST_F(TrainingSessionTest, ARebuiltSessionHasTheSamePosteriorAndContinues)
{
    const auto& env = *resources().environment("Move the blue chair to the purple room");
    session::SessionSnapshot before;
    {
        session::VirtualScheduler s;
        auto page = std::make_shared<ScriptedPage>(s);
        auto session = make_session(sabl_block(env.command), s);
        page->session = session;
        attach_oracle(*page, env);
        session->start();
        session->attach(page);
        // Stop mid-block, as a kill -9 would: the session object is simply dropped.
        s.run(s.now() + std::chrono::seconds(6));
        before = session->snapshot();
        ASSERT_FALSE(before.ended);
        ASSERT_GE(before.completed_steps, 2);
        page->session.reset();
        page->on_step = nullptr;
        session->detach(page.get());
        s.run(s.now()); // let queued writes finish
    }
    session::VirtualScheduler s2;
    auto page = std::make_shared<ScriptedPage>(s2);
    auto rebuilt = make_session(sabl_block(env.command), s2);
    page->session = rebuilt;
    rebuilt->start();
    s2.run(s2.now());
    auto after = rebuilt->snapshot();
    EXPECT_EQ(after.session_id, before.session_id);
    EXPECT_EQ(after.completed_steps, before.completed_steps);
    EXPECT_EQ(after.actions, before.actions);
    EXPECT_EQ(after.beliefs, before.beliefs); // bit-identical posterior
    rebuilt->attach(page);
    s2.run(s2.now());
    const auto welcome = page->of_type("welcome");
    ASSERT_EQ(welcome.size(), 1U);
    EXPECT_TRUE(welcome[0]["resumed"].get<bool>());
    // Presses stored before the "crash" are known: a resend is acknowledged, not counted again.
    page->next_seq = 0;
    page->press_after(milliseconds(0), before.completed_steps, 1);
    s2.run(s2.now() + milliseconds(10));
    EXPECT_EQ(page->of_type("ack").size(), 1U);
    auto d = db();
    SQLite::Statement count(d, "SELECT count(*) FROM training_feedback WHERE client_seq = 0");
    ASSERT_TRUE(count.executeStep());
    EXPECT_EQ(count.getColumn(0).getInt(), 1);
}

TEST_F(TrainingSessionTest, AReconnectWithinTheGracePeriodContinuesTheSameSession)
{
    session::VirtualScheduler s;
    auto [first, session] = start_attached(scripted_block(1000, 6), s);
    s.run(s.now() + milliseconds(2500));
    first->press_after(milliseconds(0), 2, 1);
    s.run(s.now() + milliseconds(1));
    session->detach(first.get());
    s.run(s.now() + std::chrono::seconds(60)); // within the 120 s grace
    EXPECT_FALSE(session->snapshot().ended);
    auto second = std::make_shared<ScriptedPage>(s);
    second->session = session;
    second->next_seq = 0; // the old page's pending press is resent with its seq
    session->attach(second);
    second->press_after(milliseconds(0), 2, 1);
    s.run();
    const auto snap = session->snapshot();
    EXPECT_EQ(snap.stop_reason, "step_limit");
    EXPECT_EQ(snap.completed_steps, 6);
    EXPECT_EQ(second->of_type("welcome").at(0)["step"], 2);
    auto d = db();
    SQLite::Statement count(d, "SELECT count(*) FROM training_feedback");
    ASSERT_TRUE(count.executeStep());
    EXPECT_EQ(count.getColumn(0).getInt(), 1); // no duplicate row
    EXPECT_EQ(snap.credited[2], 1);
}

TEST_F(TrainingSessionTest, PastTheGracePeriodTheBlockIsAbandoned)
{
    session::VirtualScheduler s;
    auto [page, session] = start_attached(scripted_block(1000, 50), s);
    s.run(s.now() + milliseconds(1500));
    session->detach(page.get());
    s.run();
    EXPECT_EQ(session->snapshot().stop_reason, "abandoned");
}


std::string stored_stop_reason(SQLite::Database d)
{
    SQLite::Statement q(d, "SELECT coalesce(stop_reason, ''), ended_us IS NOT NULL FROM training_sessions");
    if (!q.executeStep() || q.getColumn(1).getInt() == 0) {
        return "";
    }
    return q.getColumn(0).getString();
}

TEST_F(TrainingSessionTest, TheFinishButtonEndsTheBlockAndClosesTheOpenWindow)
{
    session::VirtualScheduler s;
    auto [page, session] = start_attached(scripted_block(1000, 50), s);
    s.run(s.now() + milliseconds(1500)); // step 1's window is open
    page->press_after(milliseconds(0), 1, -1);
    page->send_after(milliseconds(100), {{"v", 1}, {"type", "finish"}, {"seq", 1}, {"step", 1}, {"t", 9.0}});
    s.run();
    const auto snap = session->snapshot();
    EXPECT_EQ(snap.stop_reason, "finish_button");
    EXPECT_EQ(snap.completed_steps, 2);
    EXPECT_EQ(snap.credited, (std::vector<int>{0, -1})); // the open window's press still counts
    EXPECT_EQ(stored_stop_reason(db()), "finish_button");
}

// The flow the session reports its end to; it answers when told to (as its
// commit would), or at once.
struct ReportedEnds final : flow::TrainingGateway {
    std::optional<flow::TrainingAssignment> current_training(std::string_view) override { return std::nullopt; }
    void training_finished(const flow::TrainingAssignment&, const flow::TrainingOutcome& outcome,
                           std::function<void(bool)> done) override
    {
        reasons.push_back(outcome.stop_reason);
        if (answer_at_once) {
            done(true);
        } else {
            pending = std::move(done);
        }
    }
    bool answer_at_once = true;
    std::vector<std::string> reasons;
    std::function<void(bool)> pending;
};

// The end of a block and the flow's advance are two commits. A kill between
// them left the flow on a block that, rebuilt, only said "ended": the
// participant could never go on. A rebuilt ended block reports its end again
// (the flow records it once), and a page that connects meanwhile hears
// "ended" once the report is back, never a welcome.
TEST_F(TrainingSessionTest, ARebuiltEndedBlockReportsItsEndAgainBeforeSayingEnded)
{
    {
        session::VirtualScheduler s;
        ReportedEnds lost; // the "crash": the flow's commit never answers
        lost.answer_at_once = false;
        auto page = std::make_shared<ScriptedPage>(s);
        auto session = make_session(scripted_block(1000, 50), s, std::shared_ptr<session::VirtualScheduler>(&s, [](auto*) {}),
                                    42, &lost);
        page->session = session;
        session->start();
        session->attach(page);
        s.run(s.now() + milliseconds(1500));
        page->send_after(milliseconds(0), {{"v", 1}, {"type", "finish"}, {"seq", 0}, {"step", 1}, {"t", 9.0}});
        s.run(s.now() + milliseconds(100));
        ASSERT_EQ(lost.reasons, (std::vector<std::string>{"finish_button"}));
        EXPECT_TRUE(page->of_type("ended").empty()); // the page hears it only after the flow's commit
        page->session.reset();
        session->detach(page.get());
        s.run(s.now());
    }
    ASSERT_EQ(stored_stop_reason(db()), "finish_button");
    session::VirtualScheduler s2;
    ReportedEnds flow;
    flow.answer_at_once = false;
    auto page = std::make_shared<ScriptedPage>(s2);
    auto rebuilt = make_session(scripted_block(1000, 50), s2, std::shared_ptr<session::VirtualScheduler>(&s2, [](auto*) {}),
                                42, &flow);
    page->session = rebuilt;
    rebuilt->start();
    rebuilt->attach(page);
    page->press_after(milliseconds(0), 1, 1);
    s2.run(s2.now() + milliseconds(100));
    EXPECT_EQ(flow.reasons, (std::vector<std::string>{"finish_button"}));
    EXPECT_TRUE(page->of_type("welcome").empty());
    EXPECT_TRUE(page->of_type("ended").empty());
    ASSERT_TRUE(flow.pending);
    flow.pending(true);
    s2.run(s2.now() + milliseconds(100));
    ASSERT_EQ(page->of_type("ended").size(), 1U);
    EXPECT_EQ(page->of_type("ended")[0]["stop_reason"], "finish_button");
    EXPECT_EQ(page->closed_with, session::close_code::ended);
    EXPECT_TRUE(rebuilt->snapshot().ended);
}

// A refused report (the participant's other commit in flight) is asked again.
TEST_F(TrainingSessionTest, ARefusedEndReportIsAskedAgain)
{
    struct RefusesTwice final : flow::TrainingGateway {
        std::optional<flow::TrainingAssignment> current_training(std::string_view) override { return std::nullopt; }
        void training_finished(const flow::TrainingAssignment&, const flow::TrainingOutcome&,
                               std::function<void(bool)> done) override
        {
            done(++reports > 2);
        }
        int reports = 0;
    } flow;
    session::VirtualScheduler s;
    auto page = std::make_shared<ScriptedPage>(s);
    auto session =
        make_session(scripted_block(1000, 3), s, std::shared_ptr<session::VirtualScheduler>(&s, [](auto*) {}), 42, &flow);
    page->session = session;
    session->start();
    session->attach(page);
    s.run();
    EXPECT_EQ(flow.reports, 3);
    EXPECT_EQ(page->of_type("ended").size(), 1U);
}

// A press that reaches the block after "Finish training" belongs to no
// window: it is not credited, but it is stored, so no input is lost. (Its
// ack would follow "ended", which closes the connection first.)
TEST_F(TrainingSessionTest, AnInputAfterFinishIsKeptUncredited)
{
    session::VirtualScheduler s;
    auto [page, session] = start_attached(scripted_block(1000, 50), s);
    s.run(s.now() + milliseconds(1500)); // step 1's window is open
    // Both arrive before the finish is stored: the press lands while the block is ending.
    page->reply({{"v", 1}, {"type", "finish"}, {"seq", 0}, {"step", 1}, {"t", 9.0}});
    page->reply({{"v", 1}, {"type", "feedback"}, {"seq", 1}, {"step", 1}, {"value", 1}, {"input", "key"}, {"t", 9.5}});
    s.run();
    const auto snap = session->snapshot();
    EXPECT_EQ(snap.stop_reason, "finish_button");
    EXPECT_EQ(snap.credited, (std::vector<int>{0, 0}));
    auto d = db();
    EXPECT_EQ(d.execAndGet("SELECT count(*) FROM training_feedback").getInt(), 0);
    ASSERT_EQ(d.execAndGet("SELECT count(*) FROM training_inputs_after_end").getInt(), 1);
    EXPECT_EQ(d.execAndGet("SELECT kind || ' ' || value || ' ' || shown_step || ' ' || input || ' ' || client_seq "
                           "FROM training_inputs_after_end")
                  .getString(),
              "feedback 1 1 key 1");
}

TEST_F(TrainingSessionTest, TheStepLimitIsStored)
{
    session::VirtualScheduler s;
    auto [page, session] = start_attached(scripted_block(700, 5), s);
    s.run();
    EXPECT_EQ(session->snapshot().completed_steps, 5);
    EXPECT_EQ(stored_stop_reason(db()), "step_limit");
}

json timed_block(int interval_ms, double limit_s)
{
    json b = scripted_block(interval_ms, 1);
    b["stop"] = {{"time_limit_s", limit_s}};
    return b;
}

TEST_F(TrainingSessionTest, TheTimeLimitEndsTheBlockAtTheLimitAndCreditsTheCutWindow)
{
    // 1 s steps and a 2.5 s limit: windows of 1 s, 1 s, then the 0.5 s left.
    session::VirtualScheduler s;
    auto page = std::make_shared<ScriptedPage>(s);
    auto session = make_session(timed_block(1000, 2.5), s);
    page->session = session;
    page->on_step = [&](const json& m) {
        if (m["index"] == 2) {
            page->press_after(milliseconds(400), 2, 1);
        }
    };
    session->start();
    session->attach(page);
    const auto started = s.now();
    s.run();
    const auto snap = session->snapshot();
    EXPECT_EQ(snap.stop_reason, "time_limit");
    EXPECT_EQ(snap.completed_steps, 3);
    EXPECT_EQ(snap.credited, (std::vector<int>{0, 0, 1}));
    EXPECT_EQ(std::chrono::duration_cast<std::chrono::microseconds>(s.now() - started).count(), 2'500'000);
    auto d = db();
    EXPECT_EQ(stored_stop_reason(SQLite::Database((dir_ / "db.sqlite").string(), SQLite::OPEN_READONLY)), "time_limit");
    SQLite::Statement q(d, "SELECT interval_ms, closed_us - scheduled_us FROM training_steps ORDER BY step_index");
    std::vector<std::pair<double, std::int64_t>> rows;
    while (q.executeStep()) {
        rows.emplace_back(q.getColumn(0).getDouble(), q.getColumn(1).getInt64());
    }
    // T stays the speed model's; the window is what the limit left.
    EXPECT_EQ(rows, (std::vector<std::pair<double, std::int64_t>>{{1000.0, 1'000'000}, {1000.0, 1'000'000}, {1000.0, 500'000}}));
}

TEST_F(TrainingSessionTest, ATimeLimitedSessionRebuildsWithTheSameTimeLeft)
{
    // 0.8 s steps, 3 s limit: 0.8, 0.8, 0.8, 0.6. Drop after two steps,
    // rebuild: the rebuilt session still ends at 3 s of stepping.
    {
        session::VirtualScheduler s;
        auto [page, session] = start_attached(timed_block(800, 3.0), s);
        s.run(s.now() + milliseconds(1700));
        ASSERT_EQ(session->snapshot().completed_steps, 2);
        session->detach(page.get());
        s.run(s.now());
    }
    session::VirtualScheduler s2;
    auto [page, rebuilt] = start_attached(timed_block(800, 3.0), s2);
    const auto started = s2.now();
    s2.run();
    EXPECT_EQ(rebuilt->snapshot().stop_reason, "time_limit");
    EXPECT_EQ(rebuilt->snapshot().completed_steps, 4);
    EXPECT_EQ(std::chrono::duration_cast<std::chrono::microseconds>(s2.now() - started).count(), 1'400'000);
}


} // namespace
