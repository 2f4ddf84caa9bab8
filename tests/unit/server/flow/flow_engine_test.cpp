// The flow engine against a real SQLite file through the Writer: starts,
// resumes, submissions acknowledged after commit, idempotency, the training
// gateway, completion, and a restart that loses nothing.
#include "server/flow/flow_engine.hpp"
#include "server/storage/database.hpp"
#include "server/storage/writer.hpp"
#include "server/study/study.hpp"

#include "study_fixture.hpp"

#include <SQLiteCpp/Database.h>
#include <gtest/gtest.h>

#include <future>
#include <thread>

using namespace clicker;
using nlohmann::json;

namespace {

flow::Reply wait_for(const std::function<void(flow::ReplyFn)>& call)
{
    auto promise = std::make_shared<std::promise<flow::Reply>>();
    auto future = promise->get_future();
    call([promise](flow::Reply r) { promise->set_value(std::move(r)); });
    return future.get();
}

std::map<std::string, std::string> prolific(const std::string& pid)
{
    return {{"PROLIFIC_PID", pid}, {"STUDY_ID", "s1"}, {"SESSION_ID", "x1"}};
}

json survey_answers()
{
    return {{"answers",
             {{"age", 30}, {"gender", "man"}, {"dog_ownership", "past"}, {"training_experience", "some"},
              {"techniques", json::array({"treats"})}, {"attention_1", "1"}, {"games", "2"}}}};
}

int count(const std::filesystem::path& db, const std::string& sql)
{
    SQLite::Database d(db.string(), SQLite::OPEN_READONLY);
    return d.execAndGet(sql).getInt();
}

struct Engine {
    study::Study study = *study::load_study(clicker::testing::shipped_study()).study;
    std::filesystem::path db = clicker::testing::fresh_temp_dir("flow") / "db.sqlite";
};

} // namespace

TEST(FlowEngine, ConcurrentStartsWithOnePidGiveOneParticipant)
{
    Engine e;
    storage::Writer writer(e.db, 1000);
    flow::FlowEngine engine(e.study, writer);
    std::vector<std::future<flow::Reply>> replies;
    std::vector<std::thread> threads;
    std::vector<std::shared_ptr<std::promise<flow::Reply>>> promises;
    for (int i = 0; i < 50; ++i) {
        promises.push_back(std::make_shared<std::promise<flow::Reply>>());
        replies.push_back(promises.back()->get_future());
    }
    for (int i = 0; i < 50; ++i) {
        threads.emplace_back([&, i] { engine.start(prolific("PID-A"), "", [p = promises[static_cast<std::size_t>(i)]](flow::Reply r) { p->set_value(r); }); });
    }
    for (auto& t : threads) {
        t.join();
    }
    std::set<std::string> tokens;
    for (auto& f : replies) {
        const auto r = f.get();
        EXPECT_EQ(r.status, 200);
        tokens.insert(r.token);
    }
    EXPECT_EQ(tokens.size(), 1u);
    writer.stop();
    EXPECT_EQ(count(e.db, "SELECT COUNT(*) FROM participants"), 1);
    EXPECT_EQ(count(e.db, "SELECT starts FROM external_ids"), 50);
}

TEST(FlowEngine, AParticipantWalksTheFlowAndARestartLosesNothing)
{
    Engine e;
    std::string token;
    {
        storage::Writer writer(e.db, 1000);
        flow::FlowEngine engine(e.study, writer);
        const auto start = wait_for([&](flow::ReplyFn r) { engine.start(prolific("PID-B"), "", r); });
        ASSERT_EQ(start.status, 200);
        token = start.token;
        EXPECT_EQ(start.body["view"]["phase"]["type"], "consent");
        EXPECT_EQ(start.body["view"]["phase"]["params"]["text"][0]["kind"], "h1");

        // Not the current phase, bad input, then the consent.
        EXPECT_EQ(wait_for([&](flow::ReplyFn r) { engine.submit(token, 1, survey_answers(), r); }).status, 409);
        EXPECT_EQ(wait_for([&](flow::ReplyFn r) { engine.submit(token, 0, {{"agree", 3}}, r); }).status, 422);
        const auto consent = wait_for([&](flow::ReplyFn r) { engine.submit(token, 0, {{"agree", true}}, r); });
        ASSERT_EQ(consent.status, 200) << consent.body.dump();
        EXPECT_EQ(consent.body["view"]["phase"]["type"], "survey");
        // A resubmission answers the same and stores nothing twice.
        const auto again = wait_for([&](flow::ReplyFn r) { engine.submit(token, 0, {{"agree", true}}, r); });
        EXPECT_EQ(again.status, 200);
        EXPECT_EQ(again.body["duplicate"], true);

        const auto survey = wait_for([&](flow::ReplyFn r) { engine.submit(token, 1, survey_answers(), r); });
        ASSERT_EQ(survey.status, 200) << survey.body.dump();
        EXPECT_EQ(survey.body["view"]["phase"]["type"], "training");
        EXPECT_FALSE(engine.current_training("nope"));
        writer.stop();
    }
    EXPECT_EQ(count(e.db, "SELECT COUNT(*) FROM phase_results"), 2);
    EXPECT_EQ(count(e.db, "SELECT COUNT(*) FROM consents WHERE agreed = 1"), 1);
    EXPECT_EQ(count(e.db, "SELECT COUNT(*) FROM survey_responses"), 7);
    EXPECT_EQ(count(e.db, "SELECT COUNT(*) FROM participants WHERE cell IS NOT NULL AND status = 'active'"), 1);

    // Restart: the registry comes back from SQLite.
    storage::Writer writer(e.db, 1000);
    flow::FlowEngine engine(e.study, writer);
    {
        const auto db = storage::open_database(e.db, storage::Access::read_only);
        engine.restore(*db);
    }
    const auto view = engine.view(token);
    ASSERT_EQ(view.status, 200);
    EXPECT_EQ(view.body["phase"]["type"], "training");
    const auto assignment = engine.current_training(token);
    ASSERT_TRUE(assignment);
    EXPECT_EQ(assignment->phase_index, 2);
    const int interval = assignment->block["speed"]["interval_ms"];
    EXPECT_TRUE(interval == 500 || interval == 2000);
    // Resume by PID gives the same participant.
    EXPECT_EQ(wait_for([&](flow::ReplyFn r) { engine.start(prolific("PID-B"), "", r); }).token, token);

    std::promise<bool> finished;
    engine.training_finished(*assignment, {"finish_button", true, {{"steps", 40}}}, [&](bool ok) { finished.set_value(ok); });
    EXPECT_TRUE(finished.get_future().get());
    const auto done = engine.view(token);
    EXPECT_EQ(done.body["status"], "completed");
    EXPECT_EQ(done.body["phase"]["outcome"]["target"]["url"], "https://app.prolific.com/submissions/complete?cc=C1NFSDONE");
    // Starting again after completion: the "already taken part" page.
    const auto again = wait_for([&](flow::ReplyFn r) { engine.start(prolific("PID-B"), "", r); });
    EXPECT_EQ(again.body["view"]["phase"]["outcome"]["kind"], "already_done");
    writer.stop();
    EXPECT_EQ(count(e.db, "SELECT COUNT(*) FROM participants WHERE status = 'completed' AND finished_us IS NOT NULL"), 1);
}

TEST(FlowEngine, DecliningEndsWithoutACode)
{
    Engine e;
    storage::Writer writer(e.db, 1000);
    flow::FlowEngine engine(e.study, writer);
    const auto start = wait_for([&](flow::ReplyFn r) { engine.start(prolific("PID-C"), "", r); });
    const auto r = wait_for([&](flow::ReplyFn cb) { engine.submit(start.token, 0, {{"agree", false}}, cb); });
    ASSERT_EQ(r.status, 200);
    EXPECT_EQ(r.body["view"]["phase"]["outcome"]["kind"], "declined");
    EXPECT_EQ(r.body["view"]["phase"]["outcome"]["target"]["kind"], "none");
    EXPECT_FALSE(engine.current_training(start.token));
}

TEST(FlowEngine, TimedOutParticipantsReleaseTheirCell)
{
    Engine e;
    storage::Writer writer(e.db, 1000);
    std::int64_t now = 1'000'000'000'000;
    flow::FlowEngine engine(e.study, writer, [&] { return now; });
    for (const char* pid : {"P1", "P2"}) {
        const auto s = wait_for([&](flow::ReplyFn r) { engine.start(prolific(pid), "", r); });
        ASSERT_EQ(wait_for([&](flow::ReplyFn r) { engine.submit(s.token, 0, {{"agree", true}}, r); }).status, 200);
    }
    EXPECT_EQ(engine.cell_fill(), (std::vector<int>{1, 1}));
    now += std::int64_t{91} * 60 * 1000000;
    EXPECT_EQ(engine.cell_fill(), (std::vector<int>{0, 0}));
    writer.stop();
    EXPECT_EQ(count(e.db, "SELECT COUNT(*) FROM participants WHERE status = 'abandoned'"), 2);
}
