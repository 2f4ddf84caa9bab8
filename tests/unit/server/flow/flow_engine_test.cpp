// The flow engine against a real SQLite file through the Writer: starts,
// resumes, submissions acknowledged after commit, idempotency, the training
// gateway, completion, and a restart that loses nothing.
#include "server/flow/flow_engine.hpp"
#include "support/query_int.hpp"
#include "server/phases/kinds.hpp"
#include "server/storage/database.hpp"
#include "server/storage/writer.hpp"
#include "server/study/study.hpp"

#include "support/study_fixture.hpp"

#include <SQLiteCpp/Database.h>
#include <gtest/gtest.h>

#include <future>
#include <thread>

using namespace clicker;
using nlohmann::json;

namespace {

using clicker::testing::query_int;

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

struct Engine {
    study::Study study = *study::load_study(clicker::testing::shipped_study(), clicker::phases::standard_catalog()).study;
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
        threads.emplace_back([&, i] { engine.start(prolific("PID-A"), "", "10.0.0.1", [p = promises[static_cast<std::size_t>(i)]](flow::Reply r) { p->set_value(r); }); });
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
    EXPECT_EQ(query_int(e.db, "SELECT COUNT(*) FROM participants"), 1);
    EXPECT_EQ(query_int(e.db, "SELECT starts FROM external_ids"), 50);
}

// Starts that arrive while the first one's read of the PID waits for the
// writer join that read: one read, paid from the address's budget once.
// (Each used to pay and read for itself, so a slow writer turned one
// participant's repeated starts into 429s: CI saw it under load.)
TEST(FlowEngine, ConcurrentStartsOfOnePidReadItOnceAndPayOnce)
{
    Engine e;
    storage::Writer writer(e.db, 1000);
    flow::FlowLimits limits;
    limits.starts.burst = 2;
    flow::FlowEngine engine(e.study, writer, {}, limits);
    // Hold the writer, so that every start arrives while the first read waits.
    std::promise<void> release;
    std::promise<void> holding;
    ASSERT_TRUE(writer.submit({[&](SQLite::Database&) {
                                   holding.set_value();
                                   release.get_future().wait();
                               },
                               {},
                               false}));
    holding.get_future().wait();
    std::vector<std::future<flow::Reply>> replies;
    for (int i = 0; i < 50; ++i) {
        auto promise = std::make_shared<std::promise<flow::Reply>>();
        replies.push_back(promise->get_future());
        engine.start(prolific("PID-C"), "", "10.0.0.1", [promise](flow::Reply r) { promise->set_value(std::move(r)); });
    }
    release.set_value();
    std::set<std::string> tokens;
    for (auto& f : replies) {
        const auto r = f.get();
        EXPECT_EQ(r.status, 200) << r.body.dump();
        tokens.insert(r.token);
    }
    EXPECT_EQ(tokens.size(), 1u);
    // The 50 paid one start: the address has one left for a new participant.
    EXPECT_EQ(wait_for([&](flow::ReplyFn r) { engine.start(prolific("PID-D"), "", "10.0.0.1", r); }).status, 200);
    EXPECT_EQ(wait_for([&](flow::ReplyFn r) { engine.start(prolific("PID-E"), "", "10.0.0.1", r); }).status, 429);
    writer.stop();
    EXPECT_EQ(query_int(e.db, "SELECT COUNT(*) FROM participants"), 2);
    EXPECT_EQ(query_int(e.db, "SELECT starts FROM external_ids WHERE external_id = 'PID-C'"), 50);
}

TEST(FlowEngine, AParticipantWalksTheFlowAndARestartLosesNothing)
{
    Engine e;
    std::string token;
    {
        storage::Writer writer(e.db, 1000);
        flow::FlowEngine engine(e.study, writer);
        const auto start = wait_for([&](flow::ReplyFn r) { engine.start(prolific("PID-B"), "", "10.0.0.1", r); });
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
    EXPECT_EQ(query_int(e.db, "SELECT COUNT(*) FROM phase_results"), 2);
    EXPECT_EQ(query_int(e.db, "SELECT COUNT(*) FROM consents WHERE agreed = 1"), 1);
    EXPECT_EQ(query_int(e.db, "SELECT COUNT(*) FROM survey_responses"), 7);
    EXPECT_EQ(query_int(e.db, "SELECT COUNT(*) FROM participants WHERE cell IS NOT NULL AND status = 'active'"), 1);

    // Restart: the registry comes back from SQLite.
    storage::Writer writer(e.db, 1000);
    flow::FlowEngine engine(e.study, writer);
    std::vector<std::string> done_ids; // told when the flow ends, once
    engine.on_participant_done([&](const std::string& id) { done_ids.push_back(id); });
    {
        const auto db = storage::open_database(e.db, storage::Access::read_only);
        engine.restore(*db);
    }
    EXPECT_TRUE(done_ids.empty()); // reading an active participant back ends nothing
    const auto view = wait_for([&](flow::ReplyFn r) { engine.view(token, r); });
    ASSERT_EQ(view.status, 200);
    EXPECT_EQ(view.body["phase"]["type"], "training");
    const auto assignment = engine.current_training(token);
    ASSERT_TRUE(assignment);
    EXPECT_EQ(assignment->phase_index, 2);
    const int interval = assignment->block["speed"]["interval_ms"];
    EXPECT_TRUE(interval == 500 || interval == 2000);
    // The same panel submission in a browser without the cookie continues
    // the same participant with a new cookie (this process never saw the
    // old one: the database keeps only its digest); the old cookie stops.
    const auto resumed = wait_for([&](flow::ReplyFn r) { engine.start(prolific("PID-B"), "", "10.0.0.1", r); });
    ASSERT_EQ(resumed.status, 200);
    EXPECT_EQ(resumed.body["resumed"], true);
    ASSERT_FALSE(resumed.token.empty());
    EXPECT_NE(resumed.token, token);
    EXPECT_EQ(wait_for([&](flow::ReplyFn r) { engine.view(token, r); }).status, 401);
    token = resumed.token;

    std::promise<bool> finished;
    engine.training_finished(*assignment, {"finish_button", true, {{"steps", 40}}}, [&](bool ok) { finished.set_value(ok); });
    EXPECT_TRUE(finished.get_future().get());
    const auto done = wait_for([&](flow::ReplyFn r) { engine.view(token, r); });
    EXPECT_EQ(done.body["status"], "completed");
    EXPECT_EQ(done.body["phase"]["outcome"]["target"]["url"], "https://app.prolific.com/submissions/complete?cc=C1NFSDONE");
    // Starting again after completion: the "already taken part" page.
    const auto again = wait_for([&](flow::ReplyFn r) { engine.start(prolific("PID-B"), "", "10.0.0.1", r); });
    EXPECT_EQ(again.body["view"]["phase"]["outcome"]["kind"], "already_done");
    writer.stop();
    EXPECT_EQ(done_ids, (std::vector<std::string>{assignment->participant_id}));
    EXPECT_EQ(query_int(e.db, "SELECT COUNT(*) FROM participants WHERE status = 'completed' AND finished_us IS NOT NULL"), 1);
    // The database holds digests of the cookies, never a cookie.
    EXPECT_EQ(query_int(e.db, "SELECT COUNT(*) FROM participants WHERE length(token) = 64 AND token <> '" + token + "'"), 1);
}

TEST(FlowEngine, DecliningEndsWithoutACode)
{
    Engine e;
    storage::Writer writer(e.db, 1000);
    flow::FlowEngine engine(e.study, writer);
    int done = 0;
    engine.on_participant_done([&](const std::string&) { ++done; });
    const auto start = wait_for([&](flow::ReplyFn r) { engine.start(prolific("PID-C"), "", "10.0.0.1", r); });
    const auto r = wait_for([&](flow::ReplyFn cb) { engine.submit(start.token, 0, {{"agree", false}}, cb); });
    ASSERT_EQ(r.status, 200);
    EXPECT_EQ(done, 1);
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
    int done = 0;
    engine.on_participant_done([&](const std::string&) { ++done; });
    for (const char* pid : {"P1", "P2"}) {
        const auto s = wait_for([&](flow::ReplyFn r) { engine.start(prolific(pid), "", "10.0.0.1", r); });
        ASSERT_EQ(wait_for([&](flow::ReplyFn r) { engine.submit(s.token, 0, {{"agree", true}}, r); }).status, 200);
    }
    EXPECT_EQ(engine.cell_fill(), (std::vector<int>{1, 1}));
    now += std::int64_t{91} * 60 * 1000000;
    EXPECT_EQ(engine.cell_fill(), (std::vector<int>{0, 0}));
    writer.stop();
    EXPECT_EQ(done, 2);
    EXPECT_EQ(query_int(e.db, "SELECT COUNT(*) FROM participants WHERE status = 'abandoned'"), 2);
}

TEST(FlowEngine, APanelIdWithAnotherSubmissionIsRefusedAndMovesNoData)
{
    Engine e;
    storage::Writer writer(e.db, 1000);
    flow::FlowEngine engine(e.study, writer);
    const auto first = wait_for([&](flow::ReplyFn r) { engine.start(prolific("PID-V"), "", "10.0.0.1", r); });
    ASSERT_EQ(first.status, 200);
    ASSERT_EQ(wait_for([&](flow::ReplyFn r) { engine.submit(first.token, 0, {{"agree", true}}, r); }).status, 200);
    // Someone who knows the Prolific id, with another SESSION_ID and no cookie.
    auto other = prolific("PID-V");
    other["SESSION_ID"] = "someone-else";
    const auto refused = wait_for([&](flow::ReplyFn r) { engine.start(other, "", "10.0.0.9", r); });
    EXPECT_EQ(refused.status, 200);
    EXPECT_TRUE(refused.token.empty());
    EXPECT_EQ(refused.body["refused"], "started_elsewhere");
    EXPECT_EQ(refused.body["view"]["phase"]["outcome"]["kind"], "started_elsewhere");
    EXPECT_FALSE(refused.body["view"].dump().find("survey") != std::string::npos);
    // The participant goes on in their own browser.
    const auto own = wait_for([&](flow::ReplyFn r) { engine.view(first.token, r); });
    EXPECT_EQ(own.body["phase"]["type"], "survey");
    // The same submission (a lost cookie) may continue.
    const auto same = wait_for([&](flow::ReplyFn r) { engine.start(prolific("PID-V"), "", "10.0.0.9", r); });
    EXPECT_EQ(same.body["resumed"], true);
    writer.stop();
    EXPECT_EQ(query_int(e.db, "SELECT COUNT(*) FROM flow_events WHERE event = 'start_refused' AND "
                          "json_extract(detail, '$.session_ref') = 'someone-else'"),
              1);
    EXPECT_EQ(query_int(e.db, "SELECT COUNT(*) FROM participants"), 1);
}

TEST(FlowEngine, OneAddressIsRefusedAfterItsBurstWhileAnotherStarts)
{
    Engine e;
    storage::Writer writer(e.db, 10000);
    std::int64_t now = 1'000'000'000'000;
    flow::FlowLimits limits;
    limits.starts = {5, 60'000'000, 1000};
    flow::FlowEngine engine(e.study, writer, [&] { return now; }, limits);
    int accepted = 0;
    int refused = 0;
    for (int i = 0; i < 40; ++i) {
        const auto r = wait_for([&](flow::ReplyFn cb) { engine.start({}, "", "10.0.0.66", cb); }); // a direct link
        accepted += r.status == 200 ? 1 : 0;
        refused += r.status == 429 ? 1 : 0;
    }
    EXPECT_EQ(accepted, 5);
    EXPECT_EQ(refused, 35);
    EXPECT_EQ(wait_for([&](flow::ReplyFn cb) { engine.start({}, "", "10.0.0.67", cb); }).status, 200);
    // A minute later the address may start one more.
    now += 60'000'000;
    EXPECT_EQ(wait_for([&](flow::ReplyFn cb) { engine.start({}, "", "10.0.0.66", cb); }).status, 200);
    writer.stop();
    EXPECT_EQ(query_int(e.db, "SELECT COUNT(*) FROM participants"), 7);
}

TEST(FlowEngine, ParticipantsWhoNeverConsentedAreCappedEvictedAndReadBackOnReturn)
{
    Engine e;
    storage::Writer writer(e.db, 10000);
    std::int64_t now = 1'000'000'000'000;
    flow::FlowLimits limits;
    limits.max_unconsented = 3;
    flow::FlowEngine engine(e.study, writer, [&] { return now; }, limits);
    std::vector<std::string> tokens;
    for (int i = 0; i < 3; ++i) {
        tokens.push_back(wait_for([&](flow::ReplyFn cb) { engine.start({}, "", "10.0.0." + std::to_string(i), cb); }).token);
    }
    // The cap: a fourth waits until someone leaves.
    EXPECT_EQ(wait_for([&](flow::ReplyFn cb) { engine.start({}, "", "10.0.0.9", cb); }).status, 503);
    // After the study's timeout without consent they leave memory, not the database.
    now += std::int64_t{91} * 60 * 1000000;
    EXPECT_EQ(wait_for([&](flow::ReplyFn cb) { engine.start({}, "", "10.0.0.9", cb); }).status, 200);
    EXPECT_EQ(engine.participants_in_memory(), 1U);
    // One of them comes back with the cookie: read back, on the consent page.
    const auto back = wait_for([&](flow::ReplyFn cb) { engine.start({}, tokens[1], "10.0.0.1", cb); });
    EXPECT_EQ(back.status, 200);
    EXPECT_EQ(back.body["resumed"], true);
    EXPECT_EQ(back.body["view"]["phase"]["type"], "consent");
    EXPECT_EQ(wait_for([&](flow::ReplyFn cb) { engine.submit(tokens[1], 0, {{"agree", true}}, cb); }).status, 200);
    writer.stop();
    EXPECT_EQ(query_int(e.db, "SELECT COUNT(*) FROM participants"), 4);
}

TEST(FlowEngine, ARestartReadsOnlyTheParticipantsInProgress)
{
    Engine e;
    std::string active_token;
    {
        storage::Writer writer(e.db, 10000);
        flow::FlowEngine engine(e.study, writer);
        for (int i = 0; i < 20; ++i) { // abandoned on the consent page
            ASSERT_EQ(wait_for([&](flow::ReplyFn cb) { engine.start({}, "", "10.0." + std::to_string(i), cb); }).status, 200);
        }
        const auto declined = wait_for([&](flow::ReplyFn cb) { engine.start(prolific("PID-D"), "", "10.1.0.1", cb); });
        ASSERT_EQ(wait_for([&](flow::ReplyFn cb) { engine.submit(declined.token, 0, {{"agree", false}}, cb); }).status, 200);
        const auto active = wait_for([&](flow::ReplyFn cb) { engine.start(prolific("PID-E"), "", "10.1.0.2", cb); });
        active_token = active.token;
        ASSERT_EQ(wait_for([&](flow::ReplyFn cb) { engine.submit(active_token, 0, {{"agree", true}}, cb); }).status, 200);
        writer.stop();
    }
    storage::Writer writer(e.db, 1000);
    flow::FlowEngine engine(e.study, writer);
    std::vector<std::string> done_ids; // told when the flow ends, once
    engine.on_participant_done([&](const std::string& id) { done_ids.push_back(id); });
    {
        const auto db = storage::open_database(e.db, storage::Access::read_only);
        engine.restore(*db);
    }
    EXPECT_EQ(engine.participants_in_memory(), 1U);
    EXPECT_EQ(engine.cell_fill()[0] + engine.cell_fill()[1], 1);
    EXPECT_FALSE(engine.current_training(active_token)); // on the survey page: no block yet
    EXPECT_EQ(wait_for([&](flow::ReplyFn cb) { engine.view(active_token, cb); }).body["phase"]["type"], "survey");
    // The one who declined is read when they come back.
    const auto again = wait_for([&](flow::ReplyFn cb) { engine.start(prolific("PID-D"), "", "10.1.0.1", cb); });
    EXPECT_EQ(again.body["view"]["phase"]["outcome"]["kind"], "declined");
    writer.stop();
}
