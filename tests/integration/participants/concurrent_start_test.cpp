// A real `clicker serve`: 50 concurrent starts with one PROLIFIC_PID give one
// participant (one row, one cookie), and the flow API walks consent and survey.
#include "server_process.hpp"

#include <SQLiteCpp/Database.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <set>
#include <thread>

using namespace clicker::testing;
namespace beast = boost::beast;
namespace http = beast::http;
using nlohmann::json;

namespace {

using clicker::testing::http_send;
using clicker::testing::set_cookie_pair;

} // namespace

TEST(Participants, FiftyConcurrentStartsWithOnePidGiveOneParticipant)
{
    const auto dir = temp_dir("participants");
    // The one-block study this test walks (consent, then the survey).
    ServerProcess server(dir / "db.sqlite", {"--study", std::string(CLICKER_SOURCE_DIR) + "/tests/fixtures/one-block-study"});
    std::vector<std::thread> threads;
    std::vector<std::string> cookies(50);
    std::vector<int> statuses(50, 0);
    for (int i = 0; i < 50; ++i) {
        threads.emplace_back([&, i] {
            const auto res = http_send(server.port(), http::verb::post, "/api/participants",
                                     R"({"query":"PROLIFIC_PID=pid-1&STUDY_ID=s&SESSION_ID=x"})");
            statuses[static_cast<std::size_t>(i)] = static_cast<int>(res.result_int());
            cookies[static_cast<std::size_t>(i)] = set_cookie_pair(res);
        });
    }
    for (auto& t : threads) {
        t.join();
    }
    for (const int s : statuses) {
        EXPECT_EQ(s, 200);
    }
    EXPECT_EQ(std::set<std::string>(cookies.begin(), cookies.end()).size(), 1u);
    EXPECT_EQ(cookies[0].rfind("clicker_participant=", 0), 0u);

    // The cookie carries the flow: consent, then the survey's validation.
    const auto flow = http_send(server.port(), http::verb::get, "/api/flow", "", cookies[0]);
    ASSERT_EQ(flow.result_int(), 200u);
    EXPECT_EQ(json::parse(flow.body())["phase"]["type"], "consent");
    const auto consent = http_send(server.port(), http::verb::post, "/api/phases/0", R"({"agree":true})", cookies[0]);
    ASSERT_EQ(consent.result_int(), 200u) << consent.body();
    EXPECT_EQ(json::parse(consent.body())["view"]["phase"]["type"], "survey");
    const auto bad = http_send(server.port(), http::verb::post, "/api/phases/1", R"({"answers":{}})", cookies[0]);
    EXPECT_EQ(bad.result_int(), 422u);
    EXPECT_EQ(http_send(server.port(), http::verb::get, "/api/flow", "").result_int(), 401u);
    server.stop();

    SQLite::Database db((dir / "db.sqlite").string(), SQLite::OPEN_READONLY);
    EXPECT_EQ(db.execAndGet("SELECT COUNT(*) FROM participants").getInt(), 1);
    EXPECT_EQ(db.execAndGet("SELECT COUNT(*) FROM external_ids WHERE external_id = 'pid-1'").getInt(), 1);
    EXPECT_EQ(db.execAndGet("SELECT starts FROM external_ids").getInt(), 50);
    EXPECT_EQ(db.execAndGet("SELECT COUNT(*) FROM consents").getInt(), 1);
}
