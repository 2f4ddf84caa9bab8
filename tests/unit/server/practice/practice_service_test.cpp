// The practice service against a real SQLite file through the Writer, with a
// stand-in for the study engine: moves and answers are stored before they are
// answered, a resend never makes a second row, the phase ends exactly once
// through training_finished, a restart rebuilds the same game from the rows,
// and floods are refused.
#include "server/practice/practice_service.hpp"

#include "server/practice/sokoban_json.hpp"
#include "server/storage/writer.hpp"
#include "server/study/study.hpp"

#include "support/temp_dir.hpp"
#include "tiny_map.hpp"

#include <SQLiteCpp/Database.h>
#include <gtest/gtest.h>

#include <atomic>
#include <future>
#include <mutex>

using namespace clicker;
using namespace clicker::practice;
using nlohmann::json;

namespace {

// The study engine's side of the seam: one participant ("tok") in one phase.
class FakeGateway final : public flow::TrainingGateway {
public:
    explicit FakeGateway(flow::TrainingAssignment a) : assignment_(std::move(a)) {}

    std::optional<flow::TrainingAssignment> current_training(std::string_view token) override
    {
        std::lock_guard lock(mutex_);
        if (token != "tok" || ended_) {
            return std::nullopt;
        }
        return assignment_;
    }

    void training_finished(const flow::TrainingAssignment& a, const flow::TrainingOutcome& outcome,
                           std::function<void(bool)> done) override
    {
        {
            std::lock_guard lock(mutex_);
            ++finished_calls;
            EXPECT_EQ(a.phase_index, assignment_.phase_index);
            last_outcome = outcome;
            ended_ = true;
        }
        done(true);
    }

    std::atomic<int> finished_calls{0};
    flow::TrainingOutcome last_outcome;

private:
    std::mutex mutex_;
    flow::TrainingAssignment assignment_;
    bool ended_ = false;
};

flow::TrainingAssignment assignment(const std::string& type, json block)
{
    flow::TrainingAssignment a;
    a.participant_id = "p-1";
    a.phase_index = 2;
    a.phase_type = type;
    a.block = std::move(block);
    a.seed = 1234;
    return a;
}

json control_block()
{
    return {{"domain", "sokoban"}, {"wins", 1}, {"losses", 1}, {"map", clicker::testing::tiny_map_rows()},
            {"passed_text", "text/passed.md"}};
}

struct PracticeFixture {
    std::filesystem::path db = clicker::testing::fresh_temp_dir("practice") / "db.sqlite";
    study::Study study;
    PracticeFixture()
    {
        study.texts["text/passed.md"] = "# Practice complete\n\nWell done.";
        // The participants row the practice rows refer to.
        storage::Writer w(db, 10);
        std::promise<bool> p;
        const bool queued = w.submit({[](SQLite::Database& d) {
                      d.exec("INSERT INTO participants (participant_id, token, study, source, seed, status, "
                             "created_us, last_active_us) VALUES ('p-1', 'tok', 's', 'direct', 1, 'active', 0, 0)");
                  },
                  [&p](bool ok, const std::string&) { p.set_value(ok); }});
        EXPECT_TRUE(queued);
        EXPECT_TRUE(p.get_future().get());
    }
    int count(const std::string& sql) const
    {
        SQLite::Database d(db.string(), SQLite::OPEN_READONLY);
        return d.execAndGet(sql).getInt();
    }
};

PracticeReply call(const std::function<void(PracticeReplyFn)>& f)
{
    auto promise = std::make_shared<std::promise<PracticeReply>>();
    auto future = promise->get_future();
    f([promise](PracticeReply r) { promise->set_value(std::move(r)); });
    return future.get();
}

std::pair<int, int> agent_of(const json& view) { return {view["state"]["agent"]["x"], view["state"]["agent"]["y"]}; }

json move_body(std::int64_t seq, const std::string& action)
{
    return {{"phase_index", 2}, {"seq", seq}, {"action", action}, {"input", "key"}, {"client_time_ms", 10.5 * seq}};
}

} // namespace

TEST(PracticeService, ControlMovesAreStoredAndThePhaseEndsOnce)
{
    PracticeFixture f;
    FakeGateway gateway(assignment("practice_control", control_block()));
    storage::Writer writer(f.db, 100);
    PracticeService service(gateway, writer, f.study);

    const auto first = call([&](auto r) { service.view("tok", r); });
    ASSERT_EQ(first.status, 200) << first.body.dump();
    EXPECT_EQ(first.body["type"], "practice_control");
    EXPECT_EQ(first.body["seq"], -1);
    EXPECT_EQ(first.body["environment"]["width"], 5);
    EXPECT_EQ(first.body["control"]["wins_needed"], 1);
    EXPECT_EQ(first.body["texts"]["passed"][0]["kind"], "h1");

    std::int64_t seq = 0;
    json view = first.body;
    const auto play = [&](const std::vector<std::string>& path) {
        for (const auto& m : path) {
            const auto r = call([&](auto reply) { service.move("tok", move_body(seq, m), reply); });
            EXPECT_EQ(r.status, 200) << r.body.dump();
            EXPECT_EQ(r.body["duplicate"], false);
            EXPECT_EQ(r.body["seq"], seq);
            view = r.body;
            ++seq;
        }
    };
    const auto win_path = clicker::testing::win_paths().at(agent_of(view));
    play(win_path);
    EXPECT_EQ(view["last"]["result"], "win");
    EXPECT_EQ(view["control"]["wins"], 1);
    EXPECT_EQ(view["ended"], false);
    EXPECT_EQ(f.count("SELECT COUNT(*) FROM practice_moves"), static_cast<int>(win_path.size()));

    // A resend of the last move: the same answer, no second row.
    const auto again = call([&](auto r) { service.move("tok", move_body(seq - 1, win_path.back()), r); });
    EXPECT_EQ(again.status, 200);
    EXPECT_EQ(again.body["duplicate"], true);
    EXPECT_EQ(again.body["last"]["result"], "win");
    EXPECT_EQ(f.count("SELECT COUNT(*) FROM practice_moves"), static_cast<int>(win_path.size()));

    const auto loss_path = clicker::testing::loss_paths().at(agent_of(view));
    play(loss_path);
    EXPECT_EQ(view["last"]["result"], "loss");
    EXPECT_EQ(view["passed"], true);
    EXPECT_EQ(view["ended"], true);
    EXPECT_EQ(gateway.finished_calls, 1);
    EXPECT_EQ(gateway.last_outcome.stop_reason, "passed");
    EXPECT_EQ(gateway.last_outcome.summary["wins"], 1);
    EXPECT_EQ(gateway.last_outcome.summary["losses"], 1);
    EXPECT_EQ(gateway.last_outcome.summary["moves"], static_cast<int>(win_path.size() + loss_path.size()));

    const auto total = static_cast<int>(win_path.size() + loss_path.size());
    EXPECT_EQ(f.count("SELECT COUNT(*) FROM practice_moves WHERE participant_id = 'p-1' AND phase_index = 2"), total);
    EXPECT_EQ(f.count("SELECT COUNT(*) FROM practice_moves WHERE result = 'win' AND wins = 1 AND episode = 0"), 1);
    EXPECT_EQ(f.count("SELECT COUNT(*) FROM practice_moves WHERE result = 'loss' AND losses = 1 AND episode = 1"), 1);
    EXPECT_EQ(f.count("SELECT MAX(client_seq) FROM practice_moves"), total - 1);
    // The last move of the loss pushes the box west into the corner (1,1).
    EXPECT_EQ(f.count("SELECT COUNT(*) FROM practice_moves WHERE result = 'loss' AND action = 'west' AND "
                      "box_x = 2 AND box_y = 1 AND next_box_x = 1 AND next_box_y = 1"),
              1);

    // The flow has moved on: the practice routes say so.
    const auto after = call([&](auto r) { service.move("tok", move_body(seq, "east"), r); });
    EXPECT_EQ(after.status, 409);
    EXPECT_EQ(after.body["practice"], false);
    EXPECT_EQ(gateway.finished_calls, 1);
    writer.stop();
}

TEST(PracticeService, BadInputIsRefusedWithAReasonAndStoresNothing)
{
    PracticeFixture f;
    FakeGateway gateway(assignment("practice_control", control_block()));
    storage::Writer writer(f.db, 100);
    PracticeService service(gateway, writer, f.study);
    const auto status = [&](json body) { return call([&](auto r) { service.move("tok", body, r); }).status; };
    EXPECT_EQ(status(move_body(0, "exit")), 400);
    EXPECT_EQ(status(move_body(0, "up")), 400);
    EXPECT_EQ(status({{"phase_index", 2}, {"seq", -1}, {"action", "east"}, {"input", "key"}, {"client_time_ms", 1}}), 400);
    EXPECT_EQ(status({{"phase_index", 2}, {"seq", 0}, {"action", "east"}, {"input", "mouse"}, {"client_time_ms", 1}}), 400);
    EXPECT_EQ(status({{"phase_index", 2}, {"seq", 0}, {"action", "east"}, {"input", "key"}}), 400);
    EXPECT_EQ(status({{"phase_index", 3}, {"seq", 0}, {"action", "east"}, {"input", "key"}, {"client_time_ms", 1}}), 409);
    // Answers are for feedback practice.
    EXPECT_EQ(call([&](auto r) { service.answer("tok", move_body(0, "east"), r); }).status, 409);
    // Someone else's cookie.
    EXPECT_EQ(call([&](auto r) { service.view("other", r); }).status, 409);
    writer.stop();
    EXPECT_EQ(f.count("SELECT COUNT(*) FROM practice_moves"), 0);
}

TEST(PracticeService, ARestartRebuildsTheGameFromTheStoredMoves)
{
    PracticeFixture f;
    json before;
    {
        FakeGateway gateway(assignment("practice_control", control_block()));
        storage::Writer writer(f.db, 100);
        PracticeService service(gateway, writer, f.study);
        const auto view = call([&](auto r) { service.view("tok", r); });
        const auto path = clicker::testing::win_paths().at(agent_of(view.body));
        std::int64_t seq = 0;
        for (const auto& m : path) {
            before = call([&](auto r) { service.move("tok", move_body(seq++, m), r); }).body;
        }
        ASSERT_EQ(before["control"]["wins"], 1);
        // One more move of the new episode.
        before = call([&](auto r) { service.move("tok", move_body(seq, "north"), r); }).body;
        writer.stop();
    }
    FakeGateway gateway(assignment("practice_control", control_block()));
    storage::Writer writer(f.db, 100);
    PracticeService service(gateway, writer, f.study);
    const auto view = call([&](auto r) { service.view("tok", r); });
    ASSERT_EQ(view.status, 200) << view.body.dump();
    EXPECT_EQ(view.body["seq"], before["seq"]);
    EXPECT_EQ(view.body["state"], before["state"]);
    EXPECT_EQ(view.body["control"], before["control"]);
    writer.stop();
}

TEST(PracticeService, FeedbackAnswersAreScoredStoredAndPass)
{
    PracticeFixture f;
    f.study.texts["text/retry.md"] = "That was not the correct move.";
    const json block{{"domain", "sokoban"}, {"method", "sfaa"}, {"required_streak", 3}, {"sequence_length", 10},
                     {"map", clicker::testing::tiny_map_rows()}, {"retry_text", "text/retry.md"}};
    FakeGateway gateway(assignment("practice_feedback", block));
    storage::Writer writer(f.db, 100);
    PracticeService service(gateway, writer, f.study);
    auto view = call([&](auto r) { service.view("tok", r); }).body;
    EXPECT_EQ(view["feedback"]["method"], "sfaa");
    EXPECT_EQ(view["feedback"]["length"], 10);
    EXPECT_EQ(view["texts"]["retry"][0]["kind"], "p");

    const auto answer = [&](std::int64_t seq, std::int64_t item, const std::string& action) {
        return call([&](auto r) {
            service.answer("tok",
                           {{"phase_index", 2}, {"seq", seq}, {"item", item}, {"action", action}, {"input", "button"},
                            {"client_time_ms", 5}},
                           r);
        });
    };
    const auto right = [&](const json& v) { return clicker::testing::win_paths().at(agent_of(v)).front(); };
    // Wrong, then three right.
    auto r = answer(0, 0, right(view) == "south" ? "east" : "south");
    ASSERT_EQ(r.status, 200) << r.body.dump();
    EXPECT_EQ(r.body["last"]["correct"], false);
    EXPECT_EQ(r.body["feedback"]["streak"], 0);
    // An answer for an item no longer shown is refused, not scored.
    EXPECT_EQ(answer(1, 0, "east").status, 409);
    view = r.body;
    for (int i = 1; i <= 3; ++i) {
        r = answer(i, i, right(view));
        ASSERT_EQ(r.status, 200) << r.body.dump();
        EXPECT_EQ(r.body["last"]["correct"], true);
        EXPECT_EQ(r.body["feedback"]["streak"], i);
        view = r.body;
    }
    EXPECT_EQ(view["ended"], true);
    EXPECT_EQ(gateway.finished_calls, 1);
    EXPECT_EQ(gateway.last_outcome.summary["answers"], 4);
    EXPECT_EQ(gateway.last_outcome.summary["correct"], 3);
    writer.stop();
    EXPECT_EQ(f.count("SELECT COUNT(*) FROM practice_answers"), 4);
    EXPECT_EQ(f.count("SELECT COUNT(*) FROM practice_answers WHERE correct = 1 AND answer = optimal_actions"), 3);
    EXPECT_EQ(f.count("SELECT COUNT(*) FROM practice_answers WHERE method = 'sfaa' AND input = 'button'"), 4);
    EXPECT_EQ(f.count("SELECT MAX(streak) FROM practice_answers"), 3);
}

TEST(PracticeService, AFloodIsRefusedWithTooManyRequests)
{
    PracticeFixture f;
    FakeGateway gateway(assignment("practice_control", control_block()));
    storage::Writer writer(f.db, 100);
    // A clock that never moves: the bucket never refills after its burst (40).
    PracticeService service(gateway, writer, f.study, [] { return std::int64_t{1000}; });
    int ok = 0;
    int refused = 0;
    for (int i = 0; i < 45; ++i) {
        const auto r = call([&](auto reply) { service.view("tok", reply); });
        (r.status == 200 ? ok : refused) += 1;
        if (r.status != 200) {
            EXPECT_EQ(r.status, 429);
        }
    }
    EXPECT_EQ(ok, 40);
    EXPECT_EQ(refused, 5);
    writer.stop();
}
