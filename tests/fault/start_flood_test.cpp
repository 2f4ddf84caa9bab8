// Finding 2, unlimited participant creation, and finding 4, a Prolific id
// as a credential, against a real serve: starts from one address are
// refused with 429 after its bucket is spent while another address still
// starts; participants who never consented are capped study-wide (503);
// a restart does not load them back; a known PROLIFIC_PID with another
// SESSION_ID gets no token, moves no data and is recorded.
#include "fault_support.hpp"
#include "support/query_int.hpp"

#include <SQLiteCpp/Database.h>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <memory>

using namespace clicker::testing;
using namespace std::chrono_literals;
namespace http = boost::beast::http;
using nlohmann::json;

namespace {

// POST /api/participants from `source` (a loopback address): the answer.
http::response<http::string_body> start_from(unsigned short port, const std::string& source, const std::string& query,
                                             const std::string& cookie = "")
{
    boost::asio::io_context ioc;
    auto socket = clicker::fault::connect_from(ioc, port, source);
    http::request<http::string_body> req{http::verb::post, "/api/participants", 11};
    req.set(http::field::host, "127.0.0.1");
    req.set(http::field::content_type, "application/json");
    if (!cookie.empty()) {
        req.set(http::field::cookie, cookie);
    }
    req.body() = json{{"query", query}}.dump();
    req.prepare_payload();
    http::write(socket, req);
    boost::beast::flat_buffer buffer;
    http::response<http::string_body> res;
    http::read(socket, buffer, res);
    return res;
}

} // namespace

TEST(StartFlood, OneAddressIsRefusedWith429AfterItsBucketWhileAnotherStartsNormally)
{
    const auto dir = temp_dir("fault-starts");
    ServerProcess server(dir / "db.sqlite", {"--study", std::string(CLICKER_SOURCE_DIR) + "/studies/need-for-speed",
                                             "--starts-per-address", "20", "--start-refill-ms", "60000"});
    int started = 0;
    int refused = 0;
    for (int i = 0; i < 200; ++i) {
        // Made-up panel ids, as the audit's flood used: each would be a new participant.
        const auto res = start_from(server.port(), "127.0.0.1",
                                    "PROLIFIC_PID=flood" + std::to_string(i) + "&STUDY_ID=s&SESSION_ID=x" +
                                        std::to_string(i));
        started += res.result_int() == 200U;
        refused += res.result_int() == 429U;
    }
    EXPECT_EQ(started, 20);
    EXPECT_EQ(refused, 180);
    // Someone else, at another address, starts at once.
    const auto other = start_from(server.port(), "127.0.0.2", "PROLIFIC_PID=real&STUDY_ID=s&SESSION_ID=r");
    EXPECT_EQ(other.result_int(), 200U) << other.body();
    EXPECT_EQ(server.stop(), 0);
    SQLite::Database db(server.db_file().string(), SQLite::OPEN_READONLY);
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM participants"), 21);
}

TEST(StartFlood, ParticipantsWhoNeverConsentedAreCappedAndNotLoadedAtARestart)
{
    const auto dir = temp_dir("fault-unconsented");
    const std::vector<std::string> args{"--study", std::string(CLICKER_SOURCE_DIR) + "/studies/need-for-speed",
                                        "--max-unconsented", "30"};
    auto server = std::make_unique<ServerProcess>(dir / "db.sqlite", args);
    int started = 0;
    int full = 0;
    std::string a_cookie;
    // Many addresses (a botnet, or one lab's many machines): only the study-wide cap holds them.
    for (int i = 0; i < 60; ++i) {
        const auto res = start_from(server->port(), "127.0.1." + std::to_string(i + 1), "");
        started += res.result_int() == 200U;
        full += res.result_int() == 503U;
        if (res.result_int() == 200U && a_cookie.empty()) {
            a_cookie = set_cookie_pair(res);
        }
    }
    EXPECT_EQ(started, 30);
    EXPECT_EQ(full, 30);
    EXPECT_EQ(server->stop(), 0);
    // A restart reads only participants who consented: the 30 are not held
    // again (the cap would refuse the next start), so start-up does not grow
    // with abandoned starts; one who comes back is read when they do.
    server = std::make_unique<ServerProcess>(dir / "db.sqlite", args);
    EXPECT_EQ(start_from(server->port(), "127.0.2.1", "").result_int(), 200U);
    const auto back = http_send(server->port(), http::verb::get, "/api/flow", "", a_cookie);
    EXPECT_EQ(back.result_int(), 200U) << back.body();
    EXPECT_EQ(server->stop(), 0);
    SQLite::Database db(server->db_file().string(), SQLite::OPEN_READONLY);
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM participants WHERE status = 'started'"), 31);
}

TEST(PanelIds, AKnownProlificIdWithAnotherSessionGetsNoTokenAndIsRecorded)
{
    const auto dir = temp_dir("fault-panel-id");
    ServerProcess server(dir / "db.sqlite", {"--study", std::string(CLICKER_SOURCE_DIR) + "/studies/need-for-speed"});
    const std::string own_query = "PROLIFIC_PID=victim&STUDY_ID=s1&SESSION_ID=own";
    const auto first = start_from(server.port(), "127.0.0.1", own_query);
    ASSERT_EQ(first.result_int(), 200U) << first.body();
    const std::string cookie = set_cookie_pair(first);
    ASSERT_FALSE(cookie.empty());
    ASSERT_EQ(http_send(server.port(), http::verb::post, "/api/phases/0", R"({"agree":true})", cookie).result_int(),
              200U);

    // Someone who knows the Prolific id, from another browser and address.
    const auto stranger = start_from(server.port(), "127.0.0.7", "PROLIFIC_PID=victim&STUDY_ID=s1&SESSION_ID=guess");
    EXPECT_EQ(stranger.result_int(), 200U) << stranger.body();
    EXPECT_EQ(stranger[http::field::set_cookie], "") << "no token for a stranger";
    const auto body = json::parse(stranger.body(), nullptr, false);
    EXPECT_EQ(body.value("refused", ""), "started_elsewhere") << stranger.body();

    // The participant's own browser goes on; the same submission without its cookie resumes.
    const auto own = http_send(server.port(), http::verb::get, "/api/flow", "", cookie);
    EXPECT_EQ(own.result_int(), 200U);
    const auto same = start_from(server.port(), "127.0.0.8", own_query);
    EXPECT_EQ(same.result_int(), 200U);
    EXPECT_NE(same[http::field::set_cookie], "");
    EXPECT_EQ(server.stop(), 0);

    SQLite::Database db(server.db_file().string(), SQLite::OPEN_READONLY);
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM participants"), 1);
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM flow_events WHERE event = 'start_refused'"), 1);
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM consents"), 1);
}
