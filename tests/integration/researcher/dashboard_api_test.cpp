// The dashboard's API over the wire: a real `clicker serve` (the
// need-for-speed study: cells speed=fast and speed=slow) on a database with
// hand-written participants, blocks, steps and clock samples, so every count
// below is known in advance.
#include "server_process.hpp"

#include "server/auth/password_hash.hpp"
#include "server/auth/researcher_accounts.hpp"
#include "server/export/csv.hpp"
#include "server/storage/database.hpp"

#include <SQLiteCpp/Database.h>
#include <SQLiteCpp/Statement.h>
#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <chrono>
#include <map>
#include <thread>

namespace http = boost::beast::http;
using namespace clicker;
using clicker::testing::ServerProcess;
using Headers = std::vector<std::pair<std::string, std::string>>;

namespace {

using clicker::testing::http_request;
using clicker::testing::set_cookie_pair;

std::int64_t wall_us()
{
    return std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::system_clock::now().time_since_epoch())
        .count();
}

void participant(SQLite::Database& db, const std::string& id, const std::string& status, std::optional<int> cell,
                 int phase, bool consented, std::int64_t last_active)
{
    SQLite::Statement p(db, "INSERT INTO participants (participant_id, token, study, source, seed, status, cell, "
                            "cell_label, flow, current_phase, created_us, last_active_us) "
                            "VALUES (?, ?, 'need-for-speed', 'direct', 7, ?, ?, ?, '[]', ?, ?, ?)");
    p.bind(1, id);
    p.bind(2, "token-" + id);
    p.bind(3, status);
    if (cell) {
        p.bind(4, *cell);
        p.bind(5, *cell == 0 ? "speed=fast" : "speed=slow");
    }
    p.bind(6, phase);
    p.bind(7, last_active - 1000);
    p.bind(8, last_active);
    p.exec();
    if (consented) {
        SQLite::Statement c(db, "INSERT INTO consents (participant_id, version, agreed, answered_us) VALUES (?, 'v1', 1, 1)");
        c.bind(1, id);
        c.exec();
    }
}

void block(SQLite::Database& db, const std::string& session, const std::string& participant_id, bool open)
{
    SQLite::Statement t(db, "INSERT INTO training_sessions (session_id, participant_id, phase_index, attempt, phase_type, "
                            "block, seed, protocol_version, created_us, ended_us) VALUES (?, ?, 2, 0, 'training', "
                            "'{\"environment\":\"Move to the blue room\"}', 1, 1, 1, ?)");
    t.bind(1, session);
    t.bind(2, participant_id);
    if (!open) {
        t.bind(3, 2);
    }
    t.exec();
}

void step(SQLite::Database& db, const std::string& session, int index, std::int64_t sent, std::int64_t late_us)
{
    SQLite::Statement s(db, "INSERT INTO training_steps (session_id, step_index, state_before, action, state_after, "
                            "entropy, num_applicable, top_probabilities, interval_ms, scheduled_us, sent_us, closed_us, "
                            "credited_value) VALUES (?, ?, '{}', 'north', '{}', 0.5, 4, '[]', 500, ?, ?, ?, 0)");
    s.bind(1, session);
    s.bind(2, index);
    s.bind(3, sent - late_us);
    s.bind(4, sent);
    s.bind(5, sent + 500000);
    s.exec();
}

void clock_sample(SQLite::Database& db, const std::string& session, int ping, std::int64_t rtt_us, double offset_ms,
                  std::int64_t at)
{
    SQLite::Statement s(db, "INSERT INTO training_clock_samples (session_id, ping_id, sent_us, client_time_ms, "
                            "received_us, rtt_us, offset_ms) VALUES (?, ?, ?, 1.0, ?, ?, ?)");
    s.bind(1, session);
    s.bind(2, ping);
    s.bind(3, at - rtt_us);
    s.bind(4, at);
    s.bind(5, rtt_us);
    s.bind(6, offset_ms);
    s.exec();
}

// Six participants, one per interesting state; the third trains right now.
std::filesystem::path study_db(const std::filesystem::path& dir)
{
    const auto file = dir / "db.sqlite";
    auto db = storage::open_database(file, storage::Access::read_write);
    auth::add_researcher(*db, "alice", auth::hash_password("a long enough password"), 1);
    auth::add_researcher(*db, "bob", auth::hash_password("another long password"), 1);
    const std::int64_t now = wall_us();
    participant(*db, "p1-started-0000", "started", std::nullopt, 0, false, now);
    participant(*db, "p2-consented-00", "active", 1, 1, true, now);
    participant(*db, "p3-training-000", "active", 0, 2, true, now);
    participant(*db, "p4-completed-00", "completed", 0, 3, true, now - 3600000000LL);
    participant(*db, "p5-screened-000", "screened_out", std::nullopt, 1, true, now - 3600000000LL);
    participant(*db, "p6-abandoned-00", "abandoned", 1, 2, true, now - 3600000000LL);
    SQLite::Statement e(*db,
                        "INSERT INTO external_ids (study, source, external_id, participant_id) "
                        "VALUES ('need-for-speed', 'prolific', 'PROLIFICSECRET123', 'p3-training-000')");
    e.exec();
    block(*db, "s3", "p3-training-000", true);
    block(*db, "s4", "p4-completed-00", false);
    block(*db, "s6", "p6-abandoned-00", false);
    // Lateness 1, 2 and 6 ms: mean 3 ms, max 6 ms.
    step(*db, "s3", 0, now - 2000000, 1000);
    step(*db, "s3", 1, now - 1500000, 2000);
    step(*db, "s3", 2, now - 1000000, 6000);
    // RTTs 10, 30, 20 ms: median 20 ms; offsets 11.0, 11.5, 12.5 ms: spread 1.5 ms.
    clock_sample(*db, "s3", 1, 10000, 11.0, now - 3000000);
    clock_sample(*db, "s3", 2, 30000, 11.5, now - 2000000);
    clock_sample(*db, "s3", 3, 20000, 12.5, now - 1000000);
    return file;
}

std::string sign_in(unsigned short port, const std::string& name, const std::string& password, std::string& csrf)
{
    const auto res = http_request(port, http::verb::post, "/api/researcher/sign-in", {{"Content-Type", "application/json"}},
                             nlohmann::json{{"name", name}, {"password", password}}.dump());
    EXPECT_EQ(res.result(), http::status::ok) << res.body();
    csrf = nlohmann::json::parse(res.body()).value("csrf_token", "");
    const std::string set(res[http::field::set_cookie]);
    return set.substr(0, set.find(';'));
}

} // namespace

TEST(DashboardApi, EveryDashboardRouteRefusesWithoutASession)
{
    const auto dir = clicker::testing::temp_dir("dashboard");
    ServerProcess server(study_db(dir));
    const std::vector<std::pair<http::verb, std::string>> routes{
        {http::verb::get, "/api/researcher/dashboard"},
        {http::verb::get, "/api/researcher/plots"},
        {http::verb::get, "/api/researcher/plots?study=need-for-speed"},
        {http::verb::get, "/api/researcher/exports"},
        {http::verb::get, "/api/researcher/participants"},
        {http::verb::post, "/api/researcher/withdraw"},
        {http::verb::post, "/api/researcher/unlink-ids"},
        {http::verb::post, "/api/researcher/export-jobs"},
        {http::verb::get, "/api/researcher/export-jobs/0123"},
        {http::verb::get, "/api/researcher/export-jobs/0123/file"},
        {http::verb::get, "/api/researcher/export/blocks.csv"},
        {http::verb::get, "/researcher/paper_plots.js"},
        {http::verb::get, "/researcher/plots.js"},
        {http::verb::get, "/researcher/downloads.js"},
    };
    for (const auto& [verb, target] : routes) {
        for (const std::string& cookie : {std::string(), std::string("clicker_researcher=") + std::string(64, 'b')}) {
            Headers headers;
            if (!cookie.empty()) {
                headers.emplace_back("Cookie", cookie);
            }
            const auto res = http_request(server.port(), verb, target, headers, R"({"file":"blocks.csv"})");
            EXPECT_EQ(res.result(), http::status::unauthorized) << target << " answered " << res.result_int();
            EXPECT_EQ(res.body().find("p3-train"), std::string::npos) << target;
        }
    }
}

TEST(DashboardApi, SnapshotCountsStatesCellsFunnelAndTheLiveParticipant)
{
    const auto dir = clicker::testing::temp_dir("dashboard");
    // The hand-written rows are participants of the one-block study (two cells, speed fast or slow).
    ServerProcess server(study_db(dir), {"--study", std::string(CLICKER_SOURCE_DIR) + "/tests/fixtures/one-block-study"});
    std::string csrf;
    const std::string cookie = sign_in(server.port(), "alice", "a long enough password", csrf);
    const auto res = http_request(server.port(), http::verb::get, "/api/researcher/dashboard", {{"Cookie", cookie}});
    ASSERT_EQ(res.result(), http::status::ok) << res.body();
    EXPECT_EQ(res.body().find("PROLIFICSECRET123"), std::string::npos);
    const auto snap = nlohmann::json::parse(res.body());
    EXPECT_EQ(snap["served"], "need-for-speed");
    EXPECT_EQ(snap["plots"], nlohmann::json::parse(R"(["speed", "likert"])"));
    ASSERT_EQ(snap["studies"].size(), 1u);
    const auto& study = snap["studies"][0];
    EXPECT_EQ(study["states"], nlohmann::json::parse(R"({"started": 1, "consented": 1, "in_tutorial": 0, "training": 1,
        "completed": 1, "screened_out": 1, "excluded": 0, "declined": 0, "abandoned": 1})"));
    // Cell 0 (fast): p3 active + p4 completed; cell 1 (slow): p2 active, p6 abandoned (assigned, not filling).
    EXPECT_EQ(study["cells"], nlohmann::json::parse(R"([
        {"cell": 0, "label": "speed=fast", "fill": 2, "assigned": 2},
        {"cell": 1, "label": "speed=slow", "fill": 1, "assigned": 2}])"));
    EXPECT_EQ(study["funnel"], nlohmann::json::parse(R"([
        {"stage": "started", "count": 6}, {"stage": "consented", "count": 5},
        {"stage": "passed_screening", "count": 4}, {"stage": "began_training", "count": 3},
        {"stage": "completed", "count": 1}])"));
    // Live: p2 (consented, seen now, no block) and p3 (training); p1 started too but is live as well.
    std::map<std::string, nlohmann::json> live;
    for (const auto& p : snap["live"]) {
        live[p["participant"].get<std::string>()] = p;
    }
    EXPECT_EQ(live.size(), 3u);
    ASSERT_EQ(live.count("p3-train"), 1u);
    const auto& p3 = live["p3-train"];
    EXPECT_EQ(p3["condition"], "speed=fast");
    EXPECT_EQ(p3["phase"]["index"], 2);
    EXPECT_EQ(p3["phase"]["type"], "training");
    EXPECT_EQ(p3["block"]["steps"], 3);
    EXPECT_EQ(p3["block"]["environment"], "Move to the blue room");
    EXPECT_DOUBLE_EQ(p3["block"]["rtt_ms"].get<double>(), 20.0);
    EXPECT_DOUBLE_EQ(p3["block"]["clock_offset_spread_ms"].get<double>(), 1.5);
    EXPECT_DOUBLE_EQ(p3["block"]["lateness_mean_ms"].get<double>(), 3.0);
    EXPECT_DOUBLE_EQ(p3["block"]["lateness_max_ms"].get<double>(), 6.0);
    EXPECT_TRUE(live["p2-conse"]["block"].is_null());
    EXPECT_EQ(live.count("p4-compl"), 0u);
}

TEST(DashboardApi, ExportJobReportsProgressThenServesTheFileOnceAndOnlyToItsOwner)
{
    const auto dir = clicker::testing::temp_dir("dashboard");
    ServerProcess server(study_db(dir));
    std::string csrf;
    const std::string cookie = sign_in(server.port(), "alice", "a long enough password", csrf);
    const Headers signed_in{{"Cookie", cookie}, {"Content-Type", "application/json"}};
    // No CSRF token: refused.
    EXPECT_EQ(http_request(server.port(), http::verb::post, "/api/researcher/export-jobs", signed_in, R"({"file":"blocks.csv"})")
                  .result(),
              http::status::forbidden);
    Headers with_csrf = signed_in;
    with_csrf.emplace_back("X-CSRF-Token", csrf);
    EXPECT_EQ(http_request(server.port(), http::verb::post, "/api/researcher/export-jobs", with_csrf, R"({"file":"nope.csv"})")
                  .result(),
              http::status::not_found);
    EXPECT_EQ(http_request(server.port(), http::verb::post, "/api/researcher/export-jobs", with_csrf, R"([1,2)").result(),
              http::status::bad_request);
    const auto started = http_request(server.port(), http::verb::post, "/api/researcher/export-jobs", with_csrf,
                                 R"({"file":"blocks.csv","study":"need-for-speed"})");
    ASSERT_EQ(started.result(), http::status::accepted) << started.body();
    const std::string id = nlohmann::json::parse(started.body())["id"];
    nlohmann::json status;
    // Polled every 50 ms for up to 30 s (a loaded machine may be slow).
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while (std::chrono::steady_clock::now() < give_up) {
        const auto polled = http_request(server.port(), http::verb::get, "/api/researcher/export-jobs/" + id, {{"Cookie", cookie}});
        ASSERT_EQ(polled.result(), http::status::ok);
        status = nlohmann::json::parse(polled.body());
        if (status["state"] != "running") {
            break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    ASSERT_EQ(status["state"], "done") << status.dump();
    EXPECT_EQ(status["rows_done"], 3); // the three training blocks
    EXPECT_EQ(status["rows_total"], 3);
    // Another researcher sees no such job.
    std::string bob_csrf;
    const std::string bob = sign_in(server.port(), "bob", "another long password", bob_csrf);
    EXPECT_EQ(http_request(server.port(), http::verb::get, "/api/researcher/export-jobs/" + id, {{"Cookie", bob}}).result(),
              http::status::not_found);
    EXPECT_EQ(http_request(server.port(), http::verb::get, "/api/researcher/export-jobs/" + id + "/file", {{"Cookie", bob}})
                  .result(),
              http::status::not_found);
    const auto file = http_request(server.port(), http::verb::get, "/api/researcher/export-jobs/" + id + "/file", {{"Cookie", cookie}});
    ASSERT_EQ(file.result(), http::status::ok);
    EXPECT_NE(std::string(file[http::field::content_disposition]).find("blocks.csv"), std::string::npos);
    std::vector<std::vector<std::string>> rows;
    ASSERT_TRUE(exporting::parse_csv(file.body(), rows));
    ASSERT_EQ(rows.size(), 4u); // header + three blocks
    EXPECT_EQ(rows[0][0], "participant_id");
    // The same bytes as the direct download (one implementation).
    const auto direct = http_request(server.port(), http::verb::get, "/api/researcher/export/blocks.csv?study=need-for-speed",
                                {{"Cookie", cookie}});
    EXPECT_EQ(direct.body(), file.body());
    // A finished file is served once.
    EXPECT_EQ(http_request(server.port(), http::verb::get, "/api/researcher/export-jobs/" + id + "/file", {{"Cookie", cookie}})
                  .result(),
              http::status::not_found);
}

TEST(DashboardApi, PlotDataAreTheRowsOfBlocksCsv)
{
    const auto dir = clicker::testing::temp_dir("dashboard");
    ServerProcess server(study_db(dir));
    std::string csrf;
    const std::string cookie = sign_in(server.port(), "alice", "a long enough password", csrf);
    const auto res = http_request(server.port(), http::verb::get, "/api/researcher/plots", {{"Cookie", cookie}});
    ASSERT_EQ(res.result(), http::status::ok) << res.body();
    const auto plots = nlohmann::json::parse(res.body());
    EXPECT_EQ(plots["study"], "need-for-speed");
    const auto& blocks = plots["blocks"];
    ASSERT_EQ(blocks["rows"].size(), 3u);
    std::size_t total_actions = 0;
    std::size_t session = 0;
    for (std::size_t i = 0; i < blocks["columns"].size(); ++i) {
        if (blocks["columns"][i]["name"] == "total_actions") {
            total_actions = i;
            EXPECT_EQ(blocks["columns"][i]["type"], "integer");
        }
        if (blocks["columns"][i]["name"] == "session_id") {
            session = i;
        }
    }
    ASSERT_GT(total_actions, 0u);
    std::map<std::string, std::int64_t> actions;
    for (const auto& row : blocks["rows"]) {
        actions[row[session].get<std::string>()] = row[total_actions].get<std::int64_t>();
    }
    EXPECT_EQ(actions, (std::map<std::string, std::int64_t>{{"s3", 3}, {"s4", 0}, {"s6", 0}}));
    EXPECT_EQ(plots["likert"], nlohmann::json::array());
    EXPECT_EQ(http_request(server.port(), http::verb::get, "/api/researcher/plots?study=%zz", {{"Cookie", cookie}}).result(),
              http::status::bad_request);
}

TEST(DashboardApi, TheParticipantListShowsPanelIdsAndProlificsBulkLists)
{
    const auto dir = clicker::testing::temp_dir("dashboard");
    const auto file = study_db(dir);
    {
        SQLite::Database db(file.string(), SQLite::OPEN_READWRITE);
        db.exec("INSERT INTO external_ids (study, source, external_id, participant_id) VALUES "
                "('need-for-speed', 'prolific', 'PID-DONE', 'p4-completed-00'), "
                "('need-for-speed', 'prolific', 'PID-SCREENED', 'p5-screened-000'), "
                "('need-for-speed', 'prolific', 'PID-GONE', 'p6-abandoned-00')");
    }
    ServerProcess server(file);
    std::string csrf;
    const Headers signed_in{{"Cookie", sign_in(server.port(), "alice", "a long enough password", csrf)}};
    const auto res = http_request(server.port(), http::verb::get, "/api/researcher/participants", signed_in);
    ASSERT_EQ(res.result(), http::status::ok) << res.body();
    const auto list = nlohmann::json::parse(res.body());
    EXPECT_EQ(list["total"], 6);
    ASSERT_EQ(list["participants"].size(), 6U);
    std::map<std::string, nlohmann::json> by_id;
    for (const auto& p : list["participants"]) {
        by_id[p["participant_id"]] = p;
    }
    EXPECT_EQ(by_id["p3-training-000"]["external_id"], "PROLIFICSECRET123");
    EXPECT_EQ(by_id["p3-training-000"]["status"], "active");
    EXPECT_TRUE(by_id["p1-started-0000"]["external_id"].is_null());
    EXPECT_EQ(list["lists"]["approve"], nlohmann::json::array({"PID-DONE"}));
    EXPECT_EQ(list["lists"]["screened_out"], nlohmann::json::array({"PID-SCREENED"}));
    EXPECT_EQ(list["lists"]["return"], nlohmann::json::array({"PID-GONE"}));

    const auto completed =
        http_request(server.port(), http::verb::get, "/api/researcher/participants?status=completed", signed_in);
    const auto only = nlohmann::json::parse(completed.body());
    EXPECT_EQ(only["total"], 1);
    EXPECT_EQ(only["participants"][0]["participant_id"], "p4-completed-00");
    EXPECT_GT(only["participants"][0]["duration_s"].get<double>(), 0.0);

    // Withdrawal needs the CSRF token, and says what is wrong with a request.
    EXPECT_EQ(http_request(server.port(), http::verb::post, "/api/researcher/withdraw", signed_in,
                           R"({"participant_id": "p4-completed-00"})")
                  .result(),
              http::status::forbidden);
    Headers with_csrf = signed_in;
    with_csrf.emplace_back("X-CSRF-Token", csrf);
    const auto bad = http_request(server.port(), http::verb::post, "/api/researcher/withdraw", with_csrf, R"({"x": 1})");
    EXPECT_EQ(bad.result(), http::status::bad_request);
    EXPECT_NE(bad.body().find("exactly one"), std::string::npos) << bad.body();
    const auto nobody = http_request(server.port(), http::verb::post, "/api/researcher/withdraw", with_csrf,
                                     R"({"external_id": "PID-NOBODY"})");
    EXPECT_EQ(nobody.result(), http::status::not_found) << nobody.body();
    const auto done = http_request(server.port(), http::verb::post, "/api/researcher/withdraw", with_csrf,
                                   R"({"external_id": "PID-DONE", "reason": "asked by email"})");
    ASSERT_EQ(done.result(), http::status::ok) << done.body();
    EXPECT_EQ(nlohmann::json::parse(done.body())["withdrawn"], "p4-completed-00");
    const auto after = nlohmann::json::parse(
        http_request(server.port(), http::verb::get, "/api/researcher/participants", signed_in).body());
    EXPECT_EQ(after["total"], 5);
    EXPECT_EQ(after["lists"]["approve"], nlohmann::json::array());
    // Unlinking refuses while p1, p2 and p3 have not finished; forced, it removes every panel id.
    const auto refused = http_request(server.port(), http::verb::post, "/api/researcher/unlink-ids", with_csrf,
                                      R"({"study": "need-for-speed"})");
    EXPECT_EQ(refused.result(), http::status::conflict) << refused.body();
    const auto forced = http_request(server.port(), http::verb::post, "/api/researcher/unlink-ids", with_csrf,
                                     R"({"study": "need-for-speed", "force": true})");
    ASSERT_EQ(forced.result(), http::status::ok) << forced.body();
    EXPECT_EQ(nlohmann::json::parse(forced.body())["removed"], 3);
    const auto unlinked = nlohmann::json::parse(
        http_request(server.port(), http::verb::get, "/api/researcher/participants", signed_in).body());
    EXPECT_TRUE(unlinked["participants"][0]["external_id"].is_null());
    EXPECT_EQ(unlinked["lists"]["return"], nlohmann::json::array());
}
