// Issue 15's session rules in virtual time, with a real SQLite file: a
// minimum before "Finish training" (early presses recorded and refused),
// tutorial prompts that follow what the dog did and wait for the asked
// press, and the shipped need-for-speed verification, which a participant
// who never presses cannot pass.
#include "scripted_page.hpp"

#include <fstream>
#include <map>
#include <queue>

namespace {

using namespace clicker;
using nlohmann::json;
using std::chrono::milliseconds;
using clicker::testing::ScriptedPage;
using clicker::testing::scripted_block;
using TutorialAndFinishTest = clicker::testing::SessionTest;

// A phase's block of the shipped need-for-speed study, by phase id.
json shipped_block(const std::string& id)
{
    std::ifstream in(std::filesystem::path(CLICKER_SOURCE_DIR) / "studies/need-for-speed/study.json");
    const json study = json::parse(in);
    for (const auto& phase : study["phases"]) {
        if (phase.value("id", "") == id) {
            return phase["block"];
        }
    }
    ADD_FAILURE() << "no phase " << id;
    return json::object();
}

// Moves from every open cell of the tutorial house to the inside of its blue
// room (room borders are walls except at doors), as the browser tests' oracle.
std::map<std::pair<int, int>, int> blue_room_distances()
{
    std::ifstream in(std::filesystem::path(CLICKER_SOURCE_DIR) / "studies/need-for-speed/environments.json");
    const json file = json::parse(in);
    json env;
    for (const auto& e : file["environments"]) {
        if (e["command"] == "Move to the blue room") {
            env = e;
        }
    }
    const auto inside = [](const json& r, int x, int y) {
        return x >= r["left"] && x <= r["right"] && y >= r["bottom"] && y <= r["top"];
    };
    const auto open = [&](int x, int y) {
        if (x < 0 || y < 0 || x >= env["grid"]["width"] || y >= env["grid"]["height"]) {
            return false;
        }
        bool border = false;
        for (const auto& r : env["rooms"]) {
            border = border || (inside(r, x, y) && (x == r["left"] || x == r["right"] || y == r["bottom"] || y == r["top"]));
        }
        bool door = false;
        for (const auto& d : env["doors"]) {
            door = door || inside(d, x, y);
        }
        return !border || door;
    };
    std::map<std::pair<int, int>, int> dist;
    std::queue<std::pair<int, int>> queue;
    for (const auto& r : env["rooms"]) {
        if (r["color"] != "blue") {
            continue;
        }
        for (int x = r["left"].get<int>() + 1; x < r["right"].get<int>(); ++x) {
            for (int y = r["bottom"].get<int>() + 1; y < r["top"].get<int>(); ++y) {
                dist[{x, y}] = 0;
                queue.push({x, y});
            }
        }
    }
    while (!queue.empty()) {
        const auto [x, y] = queue.front();
        queue.pop();
        for (const auto& [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
            if (!dist.contains({x + dx, y + dy}) && open(x + dx, y + dy)) {
                dist[{x + dx, y + dy}] = dist[{x, y}] + 1;
                queue.push({x + dx, y + dy});
            }
        }
    }
    return dist;
}

TEST_F(TutorialAndFinishTest, FinishBeforeTheMinimumIsStoredAndRefused)
{
    session::VirtualScheduler s;
    auto page = std::make_shared<ScriptedPage>(s);
    auto session = make_session(scripted_block(1000, 20, 3), s);
    page->session = session;
    page->on_step = [&](const json& m) {
        const auto k = m["index"].get<std::int64_t>();
        if (k == 0 || k == 3) { // too early (step 1 on screen), then with step 4 on screen
            const std::int64_t seq = page->next_seq++;
            page->send_after(milliseconds(100), {{"v", 1}, {"type", "finish"}, {"seq", seq}, {"step", k}, {"t", 5.0}});
        }
    };
    session->start();
    session->attach(page);
    s.run();
    const auto welcome = page->of_type("welcome").at(0);
    EXPECT_EQ(welcome["block"]["finish_after"], json({{"steps", 3}}));
    EXPECT_EQ(welcome["block"]["finish_available"], false);
    std::vector<bool> available;
    for (const auto& m : page->of_type("step")) {
        available.push_back(m["finish_available"].get<bool>());
    }
    EXPECT_EQ(available, (std::vector<bool>{false, false, true, true}));
    EXPECT_EQ(page->of_type("finish_refused").size(), 1U);
    EXPECT_EQ(page->of_type("ack").size(), 2U); // both presses stored
    const auto snap = session->snapshot();
    ASSERT_TRUE(snap.ended);
    EXPECT_EQ(snap.stop_reason, "finish_button");
    EXPECT_EQ(snap.completed_steps, 4);
    auto d = db();
    SQLite::Statement q(d, "SELECT client_seq, shown_step, steps_shown, accepted FROM training_finish_requests "
                           "ORDER BY client_seq");
    std::vector<std::array<int, 4>> rows;
    while (q.executeStep()) {
        rows.push_back({q.getColumn(0).getInt(), q.getColumn(1).getInt(), q.getColumn(2).getInt(), q.getColumn(3).getInt()});
    }
    EXPECT_EQ(rows, (std::vector<std::array<int, 4>>{{0, 0, 1, 0}, {1, 3, 4, 1}}));
}

TEST_F(TutorialAndFinishTest, TheShippedTutorialFollowsTheDogAndWaitsForThePress)
{
    session::VirtualScheduler s;
    auto page = std::make_shared<ScriptedPage>(s);
    auto session = make_session(shipped_block("tutorial"), s);
    page->session = session;
    const auto distance = blue_room_distances();
    std::map<std::string, std::int64_t> started;     // prompt id -> step
    std::map<std::int64_t, session::SteadyTime> at;  // step -> when it arrived
    std::pair<int, int> before{4, 2};
    std::vector<std::string> moves; // "closer" / "away" / "still", per step
    page->on_step = [&](const json& m) {
        const auto k = m["index"].get<std::int64_t>();
        at[k] = s.now();
        const std::pair<int, int> after{m["state"]["agent"]["x"].get<int>(), m["state"]["agent"]["y"].get<int>()};
        moves.push_back(after == before ? "still" : distance.at(after) < distance.at(before) ? "closer" : "away");
        before = after;
        if (!m.contains("prompt")) {
            return;
        }
        const std::string id = m["prompt"]["id"];
        started[id] = k;
        // Rich text, not Markdown: "**Punish**" arrives as a strong run.
        if (id == "punish") {
            EXPECT_EQ(m["prompt"]["ask"], "punish");
            bool strong = false;
            for (const auto& run : m["prompt"]["text"][0]["inline"]) {
                strong = strong || (run["style"] == "strong" && run["text"] == "Punish");
                EXPECT_EQ(run["text"].get<std::string>().find("**"), std::string::npos);
            }
            EXPECT_TRUE(strong);
        }
        // The participant takes 5 s to answer the asked press; Finish when asked.
        if (id == "punish" || id == "reward" || id == "stuck") {
            page->press_after(milliseconds(5000), k, m["prompt"]["ask"] == "reward" ? 1 : -1);
        }
        if (id == "finish") {
            const std::int64_t seq = page->next_seq++;
            page->send_after(milliseconds(500), {{"v", 1}, {"type", "finish"}, {"seq", seq}, {"step", k}, {"t", 5.0}});
        }
    };
    session->start();
    session->attach(page);
    s.run(s.now() + std::chrono::minutes(10));
    const auto snap = session->snapshot();
    ASSERT_TRUE(snap.ended);
    EXPECT_EQ(snap.stop_reason, "finish_button");
    // The prompts followed the dog: each "asks" prompt came with a step of its kind.
    ASSERT_TRUE(started.contains("start"));
    EXPECT_EQ(started["start"], 0);
    ASSERT_TRUE(started.contains("punish")); // the dog first heads for the green room
    EXPECT_EQ(moves.at(static_cast<std::size_t>(started["punish"])), "away");
    ASSERT_TRUE(started.contains("reward"));
    EXPECT_EQ(moves.at(static_cast<std::size_t>(started["reward"])), "closer");
    ASSERT_TRUE(started.contains("finish"));
    // The asked step waited for the press (5 s), then one interval (1 s).
    const auto held = at[started["punish"] + 1] - at[started["punish"]];
    EXPECT_EQ(std::chrono::duration_cast<milliseconds>(held).count(), 6000);
    std::map<std::string, std::string> ended;
    for (const auto& m : page->of_type("prompt_end")) {
        ended[m["id"]] = m["outcome"];
        if (m["id"] == "punish") {
            EXPECT_FALSE(m["text"].empty()); // it says what was right
        }
    }
    EXPECT_EQ(ended["punish"], "done");
    EXPECT_EQ(ended["reward"], "done");
    auto d = db();
    SQLite::Statement q(d, "SELECT prompt_id, ask, outcome FROM training_tutorial_prompts ORDER BY shown_step");
    std::map<std::string, std::string> stored;
    while (q.executeStep()) {
        stored[q.getColumn(0).getString()] = q.getColumn(2).isNull() ? "open" : q.getColumn(2).getString();
    }
    EXPECT_EQ(stored["punish"], "done");
    EXPECT_EQ(stored["reward"], "done");
    EXPECT_EQ(stored["finish"], "done");
}

// (Each test has its own database: a second session of the same assignment would resume the first.)
TEST_F(TutorialAndFinishTest, TheShippedVerificationFailsWithoutPresses)
{
    session::VirtualScheduler s;
    auto [page, session] = start_attached(shipped_block("verification"), s);
    s.run(s.now() + std::chrono::minutes(5));
    const auto snap = session->snapshot();
    ASSERT_TRUE(snap.ended);
    EXPECT_EQ(snap.stop_reason, "verification_failed"); // the fresh dog does not find the room by itself
    EXPECT_EQ(snap.completed_steps, 60);
}

TEST_F(TutorialAndFinishTest, TheShippedVerificationPassesWithFeedback)
{
    const json block = shipped_block("verification");
    {
        session::VirtualScheduler s;
        auto page = std::make_shared<ScriptedPage>(s);
        auto session = make_session(block, s);
        page->session = session;
        const auto distance = blue_room_distances();
        std::pair<int, int> before{4, 2};
        page->on_step = [&](const json& m) {
            const std::pair<int, int> after{m["state"]["agent"]["x"].get<int>(), m["state"]["agent"]["y"].get<int>()};
            page->press_after(milliseconds(300), m["index"].get<std::int64_t>(),
                              distance.at(after) < distance.at(before) ? 1 : -1);
            before = after;
        };
        session->start();
        session->attach(page);
        s.run(s.now() + std::chrono::minutes(5));
        const auto snap = session->snapshot();
        ASSERT_TRUE(snap.ended);
        std::string trace;
        for (std::size_t i = 0; i < snap.actions.size(); ++i) {
            trace += snap.actions[i] + "(" + std::to_string(snap.credited[i]) + ") ";
        }
        EXPECT_EQ(snap.stop_reason, "verified") << trace << snap.beliefs.dump();
    }
}

} // namespace
