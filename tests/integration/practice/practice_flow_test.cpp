// A scripted participant passes Raza et al.'s practice phases against a real
// `clicker serve` with the paper's parameters (W = 2, L = 2, K = 7, 50 pairs)
// on the Raza map, over HTTP with the participant cookie: it plans its moves
// with the learner's own Sokoban world, makes a mistake on purpose, resends
// an input, survives a server restart, and the rows are in SQLite.
#include "server_process.hpp"
#include "support/query_int.hpp"

#include "learner/sokoban/raza_layout.hpp"
#include "learner/sokoban/world.hpp"

#include <SQLiteCpp/Database.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <deque>
#include <map>
#include <memory>

using namespace clicker::testing;
namespace beast = boost::beast;
namespace http = beast::http;
namespace sokoban = clicker::learner::sokoban;
using nlohmann::json;

namespace {

const std::filesystem::path practice_study_dir = std::filesystem::path(CLICKER_SOURCE_DIR) / "tests/integration/practice/study";

struct Response {
    unsigned status = 0;
    json body;
    std::string cookie;
};

Response request(unsigned short port, http::verb verb, const std::string& target, const std::string& body,
                 const std::string& cookie)
{
    boost::asio::io_context ioc;
    boost::asio::ip::tcp::socket socket(ioc);
    socket.connect({boost::asio::ip::make_address("127.0.0.1"), port});
    http::request<http::string_body> req{verb, target, 11};
    req.set(http::field::host, "127.0.0.1");
    req.set(http::field::content_type, "application/json");
    if (!cookie.empty()) {
        req.set(http::field::cookie, cookie);
    }
    req.body() = body;
    req.prepare_payload();
    http::write(socket, req);
    beast::flat_buffer buffer;
    http::response<http::string_body> res;
    http::read(socket, buffer, res);
    const std::string set = std::string(res[http::field::set_cookie]);
    return {res.result_int(), json::parse(res.body(), nullptr, false), set.substr(0, set.find(';'))};
}

struct Participant {
    unsigned short port;
    std::string cookie;
    std::int64_t seq = -1;

    Response get(const std::string& target) const { return request(port, http::verb::get, target, "", cookie); }
    Response post(const std::string& target, const json& body) const
    {
        return request(port, http::verb::post, target, body.dump(), cookie);
    }
};

Participant join(unsigned short port, const std::string& pid)
{
    const auto start = request(port, http::verb::post, "/api/participants",
                               json{{"query", "PROLIFIC_PID=" + pid + "&STUDY_ID=s&SESSION_ID=x"}}.dump(), "");
    EXPECT_EQ(start.status, 200u);
    Participant p{port, start.cookie};
    EXPECT_EQ(p.post("/api/phases/0", {{"agree", true}}).status, 200u);
    return p;
}

clicker::learner::StateId state_of(const sokoban::World& w, const json& s)
{
    return w.state({s["agent"]["x"], s["agent"]["y"]}, {s["box"]["x"], s["box"]["y"]});
}

// The first move of a shortest way into a deadlock (breadth first).
clicker::learner::ActionId towards_loss(const sokoban::World& w, clicker::learner::StateId s)
{
    std::map<clicker::learner::StateId, clicker::learner::ActionId> first;
    std::deque<clicker::learner::StateId> frontier{s};
    first[s] = 0;
    while (!frontier.empty()) {
        const auto at = frontier.front();
        frontier.pop_front();
        for (clicker::learner::ActionId m = 0; m < 4; ++m) {
            const auto next = w.move(at, m);
            if (first.count(next) || w.status(next) == sokoban::Status::win) {
                continue;
            }
            first[next] = at == s ? m : first[at];
            if (w.status(next) == sokoban::Status::loss) {
                return first[next];
            }
            frontier.push_back(next);
        }
    }
    ADD_FAILURE() << "no deadlock reachable";
    return 0;
}

clicker::learner::ActionId action_of(const json& name)
{
    for (clicker::learner::ActionId m = 0; m < 4; ++m) {
        if (sokoban::action_name(m) == name.get<std::string>()) {
            return m;
        }
    }
    ADD_FAILURE() << "not a move: " << name;
    return 0;
}

json move_body(int phase, std::int64_t seq, clicker::learner::ActionId m)
{
    return {{"phase_index", phase},
            {"seq", seq},
            {"action", std::string(sokoban::action_name(m))},
            {"input", "key"},
            {"client_time_ms", 100.0 + static_cast<double>(seq)}};
}

} // namespace

TEST(PracticeFlow, AScriptedParticipantPassesAllThreePracticePhases)
{
    const auto dir = temp_dir("practice");
    const sokoban::World world(sokoban::raza_layout());
    auto server = std::make_unique<ServerProcess>(dir / "db.sqlite", std::vector<std::string>{"--study", practice_study_dir.string()});
    Participant p = join(server->port(), "pid-practice");
    ASSERT_EQ(p.get("/api/flow").body["phase"]["type"], "practice_control");

    // --- practice_control: win twice, lose twice.
    auto view = p.get("/api/practice");
    ASSERT_EQ(view.status, 200u) << view.body.dump();
    EXPECT_EQ(view.body["phase_index"], 1);
    EXPECT_EQ(view.body["environment"]["width"], 7);
    EXPECT_EQ(view.body["control"]["wins_needed"], 2);
    EXPECT_EQ(view.body["control"]["losses_needed"], 2);
    int moves = 0;
    bool restarted = false;
    json state = view.body;
    while (!state.value("ended", false)) {
        ASSERT_LT(moves, 400) << "the practice should have ended";
        const auto s = state_of(world, state["state"]);
        const bool win = state["control"]["wins"].get<int>() < 2;
        const auto m = win ? world.optimal_actions(s).front() : towards_loss(world, s);
        const auto r = p.post("/api/practice/move", move_body(1, ++p.seq, m));
        ASSERT_EQ(r.status, 200u) << r.body.dump();
        ++moves;
        if (moves == 3) {
            // A resend of the same input: the same outcome, no second row.
            const auto again = p.post("/api/practice/move", move_body(1, p.seq, m));
            EXPECT_EQ(again.status, 200u);
            EXPECT_EQ(again.body["duplicate"], true);
            EXPECT_EQ(again.body["last"], r.body["last"]);
        }
        state = r.body;
        if (!restarted && state["control"]["wins"] == 1) {
            // A restart loses nothing: the game is rebuilt from its rows.
            restarted = true;
            server->stop();
            server = std::make_unique<ServerProcess>(dir / "db.sqlite", std::vector<std::string>{"--study", practice_study_dir.string()});
            p.port = server->port();
            const auto back = p.get("/api/practice");
            ASSERT_EQ(back.status, 200u) << back.body.dump();
            EXPECT_EQ(back.body["state"], state["state"]);
            EXPECT_EQ(back.body["control"], state["control"]);
            EXPECT_EQ(back.body["seq"], p.seq);
        }
    }
    EXPECT_TRUE(restarted);
    EXPECT_EQ(state["control"]["wins"], 2);
    EXPECT_EQ(state["control"]["losses"], 2);
    EXPECT_EQ(state["texts"]["passed"][0]["kind"], "h1");
    EXPECT_EQ(p.post("/api/practice/move", move_body(1, ++p.seq, 0)).status, 409u); // the phase is over

    // --- practice_feedback, SfRA: one mistake, then seven right in a row.
    auto flow = p.get("/api/flow").body;
    ASSERT_EQ(flow["phase"]["type"], "practice_feedback");
    ASSERT_EQ(flow["phase"]["index"], 2);
    state = p.get("/api/practice").body;
    EXPECT_EQ(state["feedback"]["method"], "sfra");
    EXPECT_EQ(state["feedback"]["length"], 50);
    p.seq = -1;
    int answers = 0;
    while (!state.value("ended", false)) {
        ASSERT_LT(answers, 100);
        const auto& item = state["feedback"]["item"];
        const auto s = state_of(world, item["state"]);
        const bool optimal = world.is_optimal(s, action_of(item["action"]));
        const bool mistake = answers == 2;
        const std::string feedback = (optimal != mistake) ? "reward" : "punish";
        const auto r = p.post("/api/practice/answer", {{"phase_index", 2}, {"seq", ++p.seq}, {"item", item["number"]},
                                                       {"feedback", feedback}, {"input", "key"}, {"client_time_ms", 5.0}});
        ASSERT_EQ(r.status, 200u) << r.body.dump();
        EXPECT_EQ(r.body["last"]["correct"], !mistake);
        ++answers;
        state = r.body;
    }
    EXPECT_EQ(answers, 3 + 7);
    EXPECT_EQ(state["feedback"]["streak"], 7);

    // --- practice_feedback, SfAA: the optimal arrow every time.
    flow = p.get("/api/flow").body;
    ASSERT_EQ(flow["phase"]["index"], 3);
    state = p.get("/api/practice").body;
    EXPECT_EQ(state["feedback"]["method"], "sfaa");
    p.seq = -1;
    int suggestions = 0;
    while (!state.value("ended", false)) {
        ASSERT_LT(suggestions, 20);
        const auto s = state_of(world, state["feedback"]["item"]["state"]);
        const auto r = p.post("/api/practice/answer",
                              {{"phase_index", 3}, {"seq", ++p.seq}, {"item", state["feedback"]["item"]["number"]},
                               {"action", std::string(sokoban::action_name(world.optimal_actions(s).front()))},
                               {"input", "button"}, {"client_time_ms", 7.0}});
        ASSERT_EQ(r.status, 200u) << r.body.dump();
        EXPECT_EQ(r.body["last"]["correct"], true);
        ++suggestions;
        state = r.body;
    }
    EXPECT_EQ(suggestions, 7);
    EXPECT_EQ(p.get("/api/flow").body["phase"]["type"], "completion");

    Participant other = join(server->port(), "pid-other");
    ASSERT_EQ(other.post("/api/practice/move", move_body(1, 0, 0)).status, 200u); // other's control practice
    EXPECT_EQ(other.post("/api/practice/move", json("a string, not an object")).status, 400u);
    server->stop();

    const auto db = dir / "db.sqlite";
    const std::string mine = "(SELECT participant_id FROM external_ids WHERE external_id = 'pid-practice')";
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM practice_moves WHERE participant_id = " + mine), moves);
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM practice_moves WHERE result = 'win' AND participant_id = " + mine), 2);
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM practice_moves WHERE result = 'loss' AND participant_id = " + mine), 2);
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM practice_answers WHERE phase_index = 2 AND method = 'sfra'"), answers);
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM practice_answers WHERE phase_index = 2 AND correct = 0"), 1);
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM practice_answers WHERE phase_index = 3 AND method = 'sfaa' AND correct = 1 "
                        "AND instr(',' || optimal_actions || ',', ',' || answer || ',') > 0"),
              suggestions);
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM phase_results WHERE phase_type LIKE 'practice_%' AND outcome = 'next' AND "
                        "json_extract(result, '$.stop_reason') = 'passed' AND participant_id = " + mine),
              3);
    EXPECT_EQ(query_int(db, "SELECT json_extract(result, '$.summary.wins') FROM phase_results WHERE phase_index = 1 AND "
                        "participant_id = " + mine),
              2);
}
