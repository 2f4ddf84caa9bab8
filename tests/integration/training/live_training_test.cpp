// Live training over the wire against a real `clicker serve` and a real
// SQLite file: a participant started through the participant API (its
// cookie carried by the WebSocket upgrade, as a browser does) trains a
// goal-directed SABL agent in the Cleanup world with the LAMBDAS adaptive
// (sigmoid) speed, as a scripted trainer who rewards optimal actions and
// punishes the rest. Then the same with the connection dropped mid-block,
// and with the server killed (SIGKILL) mid-block and restarted on the same
// file. In every case the stored run is compared with an uninterrupted
// in-process agent fed the same credited presses.
#include "server_process.hpp"

#include "learner/cleanup/cleanup_world.hpp"
#include "learner/cleanup/layout_json.hpp"
#include "learner/planning/environment_plans.hpp"
#include "learner/speed/speed_model.hpp"
#include "server/training/block_spec.hpp"
#include "server/training/cleanup_agent.hpp"

#include <SQLiteCpp/Database.h>
#include <SQLiteCpp/Statement.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <thread>

using namespace clicker::testing;
using namespace std::chrono_literals;
namespace http = boost::beast::http;
namespace lc = clicker::learner::cleanup;
using nlohmann::json;

namespace {

const std::filesystem::path study_dir = std::filesystem::path(CLICKER_SOURCE_DIR) / "tests/integration/training/study";

const lc::Environment& environment()
{
    static const lc::Environment env = lc::load_environments(study_dir / "environments.json").at(0);
    return env;
}

std::vector<std::string> serve_args() { return {"--study", study_dir.string()}; }

// A new participant through the participant API, past consent: its cookie.
std::string start_participant(unsigned short port)
{
    const auto start = http_send(port, http::verb::post, "/api/participants", R"({"query":""})");
    EXPECT_EQ(start.result_int(), 200U) << start.body();
    const std::string cookie = set_cookie_pair(start);
    const auto consent = http_send(port, http::verb::post, "/api/phases/0", R"({"agree":true})", cookie);
    EXPECT_EQ(consent.result_int(), 200U) << consent.body();
    return cookie;
}

lc::Positions positions_of(const json& state)
{
    lc::Positions p;
    p.agent_x = state["agent"]["x"].get<int>();
    p.agent_y = state["agent"]["y"].get<int>();
    p.direction = lc::parse_direction(state["agent"]["direction"].get<std::string>()).value();
    for (const auto& b : state["blocks"]) {
        p.block_x.push_back(b["x"].get<int>());
        p.block_y.push_back(b["y"].get<int>());
    }
    return p;
}

// The page's side, scripted: answers pings, rewards each action that is
// optimal for the environment's true task and punishes the others at once,
// keeps every press until its ack and resends the unacknowledged ones after
// every (re)connect with their sequence numbers, as web/js/training does.
class Trainer {
public:
    Trainer() : plans_(environment().layout, {environment().true_task}) {}

    struct Outcome {
        bool ended = false;
        std::string stop_reason;
        json welcome;
        std::optional<std::int64_t> first_step; // the first step index this connection saw
    };

    // Runs one connection until `ended`, or until it has seen `steps` steps
    // (then returns with the connection still open, for the caller to cut).
    Outcome run(WsClient& c, std::optional<int> steps = std::nullopt)
    {
        Outcome out;
        int seen = 0;
        for (;;) {
            boost::beast::error_code ec;
            const std::string text = c.read(20s, ec);
            if (ec) {
                ADD_FAILURE() << "the connection ended without `ended`: " << ec.message();
                return out;
            }
            const json m = json::parse(text);
            const std::string type = m["type"];
            if (type == "welcome") {
                out.welcome = m;
                positions_ = positions_of(m["state"]);
                next_seq_ = std::max(next_seq_, m["next_seq"].get<std::int64_t>());
                for (const auto& [seq, message] : unacked_) {
                    c.send(message);
                    ++resent_;
                }
            } else if (type == "ping") {
                c.send(json{{"v", 1}, {"type", "pong"}, {"id", m["id"]}, {"t", 1.0}}.dump());
            } else if (type == "step") {
                const auto index = m["index"].get<std::int64_t>();
                if (!out.first_step) {
                    out.first_step = index;
                }
                const auto s = plans_.space()->find(positions_).value();
                const auto optimal = plans_.planner(0)->optimal_actions(s);
                const auto a = lc::parse_action(m["action"].get<std::string>()).value();
                const bool right = std::find(optimal.begin(), optimal.end(), a) != optimal.end();
                positions_ = positions_of(m["state"]);
                const std::int64_t seq = next_seq_++;
                const std::string press = json{{"v", 1},         {"type", "feedback"}, {"seq", seq},
                                               {"step", index},  {"value", right ? 1 : -1},
                                               {"input", "key"}, {"t", 2.0}}
                                              .dump();
                unacked_[seq] = press;
                sent_.insert(seq);
                c.send(press);
                if (steps && ++seen >= *steps) {
                    return out;
                }
            } else if (type == "ack") {
                unacked_.erase(m["seq"].get<std::int64_t>());
                acked_.insert(m["seq"].get<std::int64_t>());
            } else if (type == "error") {
                ADD_FAILURE() << "the server refused a message: " << m.dump();
            } else if (type == "ended") {
                out.ended = true;
                out.stop_reason = m["stop_reason"];
                return out;
            }
        }
    }

    [[nodiscard]] const std::set<std::int64_t>& sent() const { return sent_; }
    [[nodiscard]] const std::set<std::int64_t>& acked() const { return acked_; }
    [[nodiscard]] std::size_t unacked() const { return unacked_.size(); }
    [[nodiscard]] int resent() const { return resent_; }

private:
    clicker::learner::planning::EnvironmentPlans plans_;
    lc::Positions positions_;
    std::int64_t next_seq_ = 0;
    std::map<std::int64_t, std::string> unacked_;
    std::set<std::int64_t> sent_;
    std::set<std::int64_t> acked_;
    int resent_ = 0;
};

struct StoredRun {
    std::string session_id;
    std::string block;
    std::uint64_t seed = 0;
    std::string stop_reason;
    json summary;
    struct Step {
        std::int64_t index;
        std::string action;
        double entropy;
        double interval_ms;
        std::int64_t scheduled_us, closed_us, paused_us;
        int credited;
        json beliefs;
    };
    std::vector<Step> steps;
    // Every press: (credited_step, value) in arrival order, and the seqs.
    std::vector<std::pair<std::int64_t, int>> presses;
    std::vector<std::int64_t> seqs;
};

StoredRun read_run(const std::filesystem::path& db_file)
{
    SQLite::Database db(db_file.string(), SQLite::OPEN_READONLY);
    StoredRun run;
    SQLite::Statement s(db, "SELECT session_id, block, seed, coalesce(stop_reason, ''), coalesce(summary, 'null') "
                            "FROM training_sessions");
    if (!s.executeStep()) {
        ADD_FAILURE() << "no training session was stored";
        return run;
    }
    run.session_id = s.getColumn(0).getString();
    run.block = s.getColumn(1).getString();
    run.seed = static_cast<std::uint64_t>(s.getColumn(2).getInt64());
    run.stop_reason = s.getColumn(3).getString();
    run.summary = json::parse(s.getColumn(4).getString());
    EXPECT_FALSE(s.executeStep()) << "one participant, one block: one session";
    SQLite::Statement q(db, "SELECT step_index, action, entropy, interval_ms, scheduled_us, closed_us, paused_us, "
                            "credited_value, beliefs FROM training_steps ORDER BY step_index");
    while (q.executeStep()) {
        run.steps.push_back({q.getColumn(0).getInt64(), q.getColumn(1).getString(), q.getColumn(2).getDouble(),
                             q.getColumn(3).getDouble(), q.getColumn(4).getInt64(), q.getColumn(5).getInt64(),
                             q.getColumn(6).getInt64(), q.getColumn(7).getInt(),
                             json::parse(q.getColumn(8).getString())});
    }
    SQLite::Statement f(db, "SELECT client_seq, credited_step, value FROM training_feedback ORDER BY received_us, client_seq");
    while (f.executeStep()) {
        run.seqs.push_back(f.getColumn(0).getInt64());
        run.presses.emplace_back(f.getColumn(1).getInt64(), f.getColumn(2).getInt());
    }
    return run;
}

// The stored run against an uninterrupted agent built in this process from
// the stored block and seed and fed the credited values: the same action at
// every step and the same posterior after it, bit for bit; and every
// credited value is the last press of its window (LAMBDAS), none lost.
void expect_replays_uninterrupted(const StoredRun& run)
{
    ASSERT_FALSE(run.steps.empty());
    const auto spec = clicker::training::parse_block(json::parse(run.block), "/block").spec.value();
    auto plans = std::make_shared<const clicker::learner::planning::EnvironmentPlans>(environment().layout,
                                                                                      environment().task_hypotheses);
    clicker::training::CleanupAgent agent(spec, environment(), plans, run.seed);
    std::map<std::int64_t, int> last_press;
    for (const auto& [step, value] : run.presses) {
        last_press[step] = value;
    }
    for (std::size_t k = 0; k < run.steps.size(); ++k) {
        const auto& s = run.steps[k];
        ASSERT_EQ(s.index, static_cast<std::int64_t>(k)) << "the stored steps have a gap";
        const auto choice = agent.choose();
        ASSERT_EQ(agent.action_name(choice.action), s.action) << "step " << k;
        EXPECT_EQ(std::clamp(choice.entropy, 0.0, 1.0), s.entropy) << "step " << k;
        agent.apply(choice.action);
        const auto it = last_press.find(s.index);
        EXPECT_EQ(s.credited, it == last_press.end() ? 0 : it->second) << "step " << k;
        agent.credit(static_cast<clicker::learner::Feedback>(s.credited));
        ASSERT_EQ(agent.beliefs(), s.beliefs) << "step " << k;
    }
}

// Every press the trainer sent is stored exactly once and acknowledged.
void expect_every_press_once(const StoredRun& run, const Trainer& trainer)
{
    const std::set<std::int64_t> stored(run.seqs.begin(), run.seqs.end());
    EXPECT_EQ(stored.size(), run.seqs.size()) << "a press was stored twice";
    EXPECT_EQ(stored, trainer.sent());
    EXPECT_EQ(trainer.acked(), trainer.sent());
    EXPECT_EQ(trainer.unacked(), 0U);
}

clicker::learner::speed::SpeedModel study_speed()
{
    // The study's block: sigmoid from 150 ms (certain) to 600 ms (uncertain), centre 0.5, slope 10.
    clicker::learner::speed::SpeedModel m;
    m.kind = clicker::learner::speed::SpeedKind::sigmoid;
    m.theta_fast = 0.150;
    m.theta_slow = 0.600;
    m.sigmoid_centre = 0.5;
    m.sigmoid_slope = 10.0;
    return m;
}

TEST(LiveTraining, AScriptedTrainerTrainsSablToTheGoalAtTheAdaptiveSpeed)
{
    const auto dir = temp_dir("live");
    ServerProcess server(dir / "db.sqlite", serve_args());
    const std::string cookie = start_participant(server.port());
    boost::asio::io_context ioc;
    WsClient client(ioc, server.port(), cookie);
    Trainer trainer;
    const auto outcome = trainer.run(client);
    ASSERT_TRUE(outcome.ended);
    EXPECT_EQ(outcome.stop_reason, "verified"); // the agent reached the true task's goal
    EXPECT_EQ(outcome.welcome["block"]["domain"], "cleanup");
    EXPECT_FALSE(outcome.welcome["resumed"].get<bool>());
    server.stop();
    const auto run = read_run(dir / "db.sqlite");
    EXPECT_EQ(run.stop_reason, "verified");
    EXPECT_EQ(run.summary["goal_reached_step"], static_cast<std::int64_t>(run.steps.size()) - 1);
    // Every recorded interval is the speed model of the recorded H, to the
    // microsecond; and the window stayed open for exactly that long on the
    // session's time line (no pause in this run), back to back.
    const auto model = study_speed();
    std::set<double> distinct;
    for (std::size_t k = 0; k < run.steps.size(); ++k) {
        const auto& s = run.steps[k];
        const auto expected_us = std::llround(model.interval_seconds(s.entropy) * 1e6);
        EXPECT_EQ(s.interval_ms, static_cast<double>(expected_us) / 1000.0) << "step " << k;
        EXPECT_EQ(s.paused_us, 0);
        EXPECT_GE(s.closed_us - s.scheduled_us, expected_us) << "step " << k;
        if (k > 0) {
            EXPECT_EQ(s.scheduled_us, run.steps[k - 1].scheduled_us + std::llround(run.steps[k - 1].interval_ms * 1000.0))
                << "deadlines are absolute: step " << k << " is due when step " << k - 1 << "'s window ends";
        }
        distinct.insert(s.interval_ms);
    }
    EXPECT_GT(distinct.size(), 1U) << "the adaptive speed should have varied with H";
    expect_replays_uninterrupted(run);
    expect_every_press_once(run, trainer);
}

TEST(LiveTraining, ADroppedConnectionResumesTheSameSessionWithoutLosingOrDoublingPresses)
{
    const auto dir = temp_dir("live");
    ServerProcess server(dir / "db.sqlite", serve_args());
    const std::string cookie = start_participant(server.port());
    Trainer trainer;
    json first_welcome;
    {
        boost::asio::io_context ioc;
        WsClient client(ioc, server.port(), cookie);
        const auto part = trainer.run(client, 5);
        ASSERT_FALSE(part.ended);
        first_welcome = part.welcome;
        // The network goes: no close frame, the last press may be unacknowledged.
        boost::system::error_code ec;
        client.stream().next_layer().close(ec);
    }
    std::this_thread::sleep_for(1s);
    boost::asio::io_context ioc;
    WsClient client(ioc, server.port(), cookie);
    const auto rest = trainer.run(client);
    ASSERT_TRUE(rest.ended);
    EXPECT_EQ(rest.stop_reason, "verified");
    EXPECT_TRUE(rest.welcome["resumed"].get<bool>());
    EXPECT_EQ(rest.welcome["session_id"], first_welcome["session_id"]);
    // The open window was frozen while the page was away and continues: the
    // step on screen is the one open when the server saw the connection go
    // (the one the first connection saw last, or a later one if the server
    // noticed late), and that window keeps the time away as paused.
    const auto shown = rest.welcome["step"].get<std::int64_t>();
    EXPECT_GE(shown, 4);
    server.stop();
    const auto run = read_run(dir / "db.sqlite");
    SQLite::Database db((dir / "db.sqlite").string(), SQLite::OPEN_READONLY);
    SQLite::Statement pauses(db, "SELECT p.step_index, p.duration_us, s.paused_us FROM training_pauses p "
                                 "JOIN training_steps s ON s.session_id = p.session_id AND s.step_index = p.step_index "
                                 "WHERE p.reason = 'disconnected'");
    ASSERT_TRUE(pauses.executeStep());
    EXPECT_EQ(pauses.getColumn(0).getInt64(), shown);
    EXPECT_GT(pauses.getColumn(1).getInt64(), 0); // up to the second away (less the server's noticing)
    EXPECT_NEAR(pauses.getColumn(2).getInt64(), pauses.getColumn(1).getInt64(), 1);
    EXPECT_FALSE(pauses.executeStep()) << "one disconnection, one pause";
    expect_replays_uninterrupted(run);
    expect_every_press_once(run, trainer);
}

std::int64_t committed_steps(const std::filesystem::path& db_file)
{
    SQLite::Database db(db_file.string(), SQLite::OPEN_READONLY);
    return db.execAndGet("SELECT count(*) FROM training_steps").getInt64();
}

TEST(LiveTraining, AKilledServerIsRestartedAndTheBlockContinuesFromItsLastCommittedStep)
{
    const auto dir = temp_dir("live");
    Trainer trainer;
    std::string cookie;
    std::string session_id;
    {
        ServerProcess server(dir / "db.sqlite", serve_args());
        cookie = start_participant(server.port());
        boost::asio::io_context ioc;
        WsClient client(ioc, server.port(), cookie);
        const auto part = trainer.run(client, 6);
        ASSERT_FALSE(part.ended);
        session_id = part.welcome["session_id"];
        // Mid-block, with step 5 shown: killed once rows 0-3 are committed
        // (on a loaded machine the writer may lag a window behind the steps
        // sent, and a page more than two steps ahead of the rebuilt session
        // is a different scenario).
        const auto give_up = std::chrono::steady_clock::now() + 10s;
        while (committed_steps(dir / "db.sqlite") < 4 && std::chrono::steady_clock::now() < give_up) {
            std::this_thread::sleep_for(10ms);
        }
        server.kill_hard();
    }
    const std::int64_t committed = committed_steps(dir / "db.sqlite");
    ASSERT_GE(committed, 4);
    ServerProcess server(dir / "db.sqlite", serve_args());
    boost::asio::io_context ioc;
    WsClient client(ioc, server.port(), cookie);
    const auto rest = trainer.run(client);
    ASSERT_TRUE(rest.ended);
    EXPECT_EQ(rest.stop_reason, "verified");
    EXPECT_TRUE(rest.welcome["resumed"].get<bool>());
    EXPECT_EQ(rest.welcome["session_id"], session_id);
    // Rebuilt from the committed rows: the step on screen is the last
    // committed one, and the block goes on with the next.
    EXPECT_EQ(rest.welcome["step"], committed - 1);
    ASSERT_TRUE(rest.first_step.has_value());
    EXPECT_EQ(*rest.first_step, committed);
    server.stop();
    const auto run = read_run(dir / "db.sqlite");
    EXPECT_EQ(run.session_id, session_id);
    // The whole block, across the crash, is the run of one uninterrupted
    // agent fed the same presses.
    expect_replays_uninterrupted(run);
    expect_every_press_once(run, trainer);
}

} // namespace
