// The chase task and Sokoban through a real `clicker serve`: one participant
// walks a study with a chase block (contextual SABL, Reward/Punish) and then
// a Sokoban block (Q-learning from action suggestions), each over its own
// WebSocket connection, as the study flow opens them one after the other.
#include "server_process.hpp"

#include "learner/sokoban/raza_layout.hpp"
#include "learner/sokoban/world.hpp"

#include <SQLiteCpp/Database.h>
#include <SQLiteCpp/Statement.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

using namespace clicker::testing;
using namespace std::chrono_literals;
namespace http = boost::beast::http;
namespace ls = clicker::learner::sokoban;
using nlohmann::json;

namespace {

const std::filesystem::path domains_study_dir =
    std::filesystem::path(CLICKER_SOURCE_DIR) / "tests/integration/training/domains_study";

// Reads one block's messages until `ended`, answering each `step` with `answer`
// (which returns the message to send, or null) and every ping with a pong.
json run_block(WsClient& c, const std::function<json(const json& step, std::int64_t seq)>& answer,
               std::vector<json>& steps, int& acks)
{
    std::int64_t seq = 0;
    for (;;) {
        boost::beast::error_code ec;
        const std::string text = c.read(20s, ec);
        if (ec) {
            ADD_FAILURE() << "the connection ended without `ended`: " << ec.message();
            return nullptr;
        }
        const json m = json::parse(text);
        if (m["type"] == "welcome") {
            seq = m["next_seq"].get<std::int64_t>();
            steps.push_back(m); // the first entry is the welcome
        } else if (m["type"] == "ping") {
            c.send(json{{"v", 1}, {"type", "pong"}, {"id", m["id"]}, {"t", 1.0}}.dump());
        } else if (m["type"] == "step") {
            steps.push_back(m);
            const json reply = answer(m, seq);
            if (!reply.is_null()) {
                c.send(reply.dump());
                ++seq;
            }
        } else if (m["type"] == "ack") {
            ++acks;
        } else if (m["type"] == "error") {
            ADD_FAILURE() << "the server refused a message: " << m.dump();
        } else if (m["type"] == "ended") {
            return m;
        }
    }
}

clicker::learner::StateId sokoban_state(const ls::World& w, const json& positions)
{
    return w.state({positions["agent"]["x"].get<int>(), positions["agent"]["y"].get<int>()},
                   {positions["box"]["x"].get<int>(), positions["box"]["y"].get<int>()});
}

TEST(LiveTrainingDomains, AChaseBlockThenASokobanBlockOverTheWire)
{
    const auto dir = temp_dir("domains");
    ServerProcess server(dir / "db.sqlite", {"--study", domains_study_dir.string()});
    const auto start = http_send(server.port(), http::verb::post, "/api/participants", R"({"query":""})");
    ASSERT_EQ(start.result_int(), 200U) << start.body();
    const std::string cookie = set_cookie_pair(start);
    ASSERT_EQ(http_send(server.port(), http::verb::post, "/api/phases/0", R"({"agree":true})", cookie).result_int(),
              200U);

    // The chase block: reward chasing the object away, punish letting it in.
    std::vector<json> chase;
    int chase_acks = 0;
    {
        boost::asio::io_context ioc;
        WsClient client(ioc, server.port(), cookie);
        const json ended = run_block(
            client,
            [](const json& step, std::int64_t seq) {
                const bool right = step["outcome"] == "chased_away";
                return json{{"v", 1},        {"type", "feedback"}, {"seq", seq}, {"step", step["index"]},
                            {"value", right ? 1 : -1}, {"input", "key"},  {"t", 3.0}};
            },
            chase, chase_acks);
        ASSERT_FALSE(ended.is_null());
        EXPECT_EQ(ended["stop_reason"], "learned");
    }
    ASSERT_GT(chase.size(), 1U);
    EXPECT_EQ(chase[0]["environment"]["domain"], "chase");
    EXPECT_EQ(chase[0]["block"]["sprites"], "snake_bird");
    EXPECT_EQ(static_cast<std::size_t>(chase_acks), chase.size() - 1); // one press per step, each stored

    // The study moves on to the Sokoban block: suggest the first optimal move.
    const ls::World world(ls::raza_layout());
    std::vector<json> soko;
    int soko_acks = 0;
    {
        boost::asio::io_context ioc;
        WsClient client(ioc, server.port(), cookie);
        const json ended = run_block(
            client,
            [&world](const json& step, std::int64_t seq) -> json {
                const auto s = sokoban_state(world, step["state"]);
                if (world.is_terminal(s)) {
                    return nullptr;
                }
                return json{{"v", 1},
                            {"type", "suggest"},
                            {"seq", seq},
                            {"step", step["index"]},
                            {"action", std::string(ls::action_name(world.optimal_actions(s).front()))},
                            {"input", "key"},
                            {"t", 4.0}};
            },
            soko, soko_acks);
        ASSERT_FALSE(ended.is_null());
        EXPECT_EQ(ended["stop_reason"], "step_limit");
    }
    ASSERT_EQ(soko.size(), 41U); // the welcome and 40 steps
    EXPECT_EQ(soko[0]["environment"]["domain"], "sokoban");
    EXPECT_EQ(soko[0]["block"]["input"], "action");
    server.stop();

    SQLite::Database db((dir / "db.sqlite").string(), SQLite::OPEN_READONLY);
    SQLite::Statement sessions(db, "SELECT phase_index, stop_reason FROM training_sessions ORDER BY phase_index");
    ASSERT_TRUE(sessions.executeStep());
    EXPECT_EQ(sessions.getColumn(0).getInt(), 1);
    EXPECT_EQ(sessions.getColumn(1).getString(), "learned");
    ASSERT_TRUE(sessions.executeStep());
    EXPECT_EQ(sessions.getColumn(0).getInt(), 2);
    EXPECT_EQ(sessions.getColumn(1).getString(), "step_limit");
    // An input that reached a block while it was ending is kept apart,
    // uncredited (training_inputs_after_end); at most one per block here.
    const auto late = [&db](const char* kind) {
        SQLite::Statement q(db, "SELECT count(*) FROM training_inputs_after_end WHERE kind = ?");
        q.bind(1, kind);
        q.executeStep();
        return q.getColumn(0).getInt();
    };
    const int late_presses = late("feedback");
    const int late_suggestions = late("suggestion");
    EXPECT_LE(late_presses, 1);
    EXPECT_LE(late_suggestions, 1);
    // An input counts for the window open when it reaches the server. With
    // 250 ms windows on a busy machine an answer sometimes arrives after the
    // next step opened (a loaded 2-core machine made 8 of 74 late at 150 ms): it
    // is then credited to that step and scored against it. So "the trainer
    // was always right" holds for the inputs that arrived in time, and the
    // late ones must stay a minority.
    const auto late_share_is_small = [&db](const char* table, const char* in_time) {
        SQLite::Statement q(db, std::string("SELECT count(*), coalesce(sum(") + in_time + "), 0), coalesce(sum((" +
                                    in_time + ") AND correct = 1), 0) FROM " + table);
        q.executeStep();
        const int all = q.getColumn(0).getInt();
        const int timely = q.getColumn(1).getInt();
        EXPECT_EQ(q.getColumn(2).getInt(), timely) << table << ": an input that arrived in time was scored wrong";
        EXPECT_LE((all - timely) * 4, all) << table << ": " << all - timely << " of " << all << " arrived late";
        return all;
    };
    const int presses = late_share_is_small("training_feedback", "credited_step = shown_step");
    EXPECT_EQ(presses + late_presses, chase_acks);
    // Every suggestion is stored and acknowledged; one that arrived in time
    // is credited to the step after the one it names, and is correct.
    const int credited = late_share_is_small("training_suggestions", "credited_step = shown_step + 1");
    EXPECT_EQ(credited + late_suggestions, soko_acks);
    SQLite::Statement opt(db, "SELECT count(*) FROM training_steps WHERE optimal IS NULL AND action <> 'exit'");
    ASSERT_TRUE(opt.executeStep());
    EXPECT_EQ(opt.getColumn(0).getInt(), 0);
}

} // namespace
