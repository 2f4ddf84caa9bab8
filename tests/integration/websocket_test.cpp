#include "server_process.hpp"

#include "server/export/csv.hpp"

#include <SQLiteCpp/Database.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>

using namespace clicker::testing;
using nlohmann::json;
using namespace std::chrono_literals;
namespace websocket = boost::beast::websocket;

namespace {

std::string feedback(int seq, std::int64_t step, int value, const char* input = "button")
{
    return json{{"v", 1}, {"type", "feedback"}, {"seq", seq}, {"step", step},
                {"value", value}, {"input", input}, {"t", 1000.25 + seq}}
        .dump();
}

std::vector<std::vector<std::string>> read_csv(const std::filesystem::path& file)
{
    std::ifstream in(file, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    std::vector<std::vector<std::string>> rows;
    EXPECT_TRUE(clicker::exporting::parse_csv(text.str(), rows)) << file;
    return rows;
}

} // namespace

TEST(WebSocket, FeedbackIsStoredAcknowledgedAndExported)
{
    const auto dir = temp_dir("ws");
    ServerProcess server(dir / "db.sqlite");
    boost::asio::io_context ioc;
    WsClient client(ioc, server.port());

    const json welcome = json::parse(client.read_until_type("welcome", 5s));
    const std::string session = welcome["session_id"];
    EXPECT_EQ(welcome["command"], "Move to the blue room");
    const json step = json::parse(client.read_until_type("step", 5s));
    const std::int64_t index = step["index"];

    client.send(feedback(0, index, 1));
    client.send(feedback(1, index, -1, "key"));
    EXPECT_EQ(json::parse(client.read_until_type("ack", 5s))["seq"], 0);
    EXPECT_EQ(json::parse(client.read_until_type("ack", 5s))["seq"], 1);
    client.send(feedback(1, index, -1, "key")); // a resend is acknowledged but stored once
    EXPECT_EQ(json::parse(client.read_until_type("ack", 5s))["seq"], 1);

    // Acknowledged means committed: another connection sees the rows now.
    SQLite::Database db(server.db_file().string(), SQLite::OPEN_READONLY);
    SQLite::Statement q(db, "SELECT client_seq, step_index, value, input FROM feedback WHERE session_id = ? "
                            "ORDER BY client_seq");
    q.bind(1, session);
    ASSERT_TRUE(q.executeStep());
    EXPECT_EQ(q.getColumn(1).getInt64(), index);
    EXPECT_EQ(q.getColumn(2).getInt(), 1);
    EXPECT_EQ(q.getColumn(3).getString(), "button");
    ASSERT_TRUE(q.executeStep());
    EXPECT_EQ(q.getColumn(2).getInt(), -1);
    EXPECT_EQ(q.getColumn(3).getString(), "key");
    EXPECT_FALSE(q.executeStep());

    const auto exported = run_clicker({"export", "--db", server.db_file().string(), "--out", (dir / "csv").string()});
    ASSERT_EQ(exported.exit_code, 0) << exported.output;
    const auto rows = read_csv(dir / "csv" / "tables" / "feedback.csv");
    ASSERT_EQ(rows.size(), 3u);
    EXPECT_EQ(rows[0], (std::vector<std::string>{"session_id", "client_seq", "step_index", "value", "input",
                                                 "client_time_ms", "received_us"}));
    EXPECT_EQ(rows[1][0], session);
    EXPECT_EQ(rows[1][2], std::to_string(index));
    EXPECT_EQ(rows[1][3], "1");
    EXPECT_EQ(rows[2][3], "-1");
    EXPECT_EQ(rows[2][5], "1001.25");
    EXPECT_GE(read_csv(dir / "csv" / "steps.csv").size(), 2u);
}

TEST(WebSocket, StepsArriveOnAbsoluteDeadlines)
{
    const auto dir = temp_dir("ws");
    ServerProcess server(dir / "db.sqlite");
    boost::asio::io_context ioc;
    WsClient client(ioc, server.port());
    ASSERT_FALSE(client.read_until_type("welcome", 5s).empty());
    for (int i = 0; i < 3; ++i) {
        ASSERT_FALSE(client.read_until_type("step", 5s).empty());
    }
    server.stop(); // the writer drains on SIGTERM
    SQLite::Database db(server.db_file().string(), SQLite::OPEN_READONLY);
    SQLite::Statement q(db, "SELECT step_index, scheduled_us FROM steps ORDER BY step_index");
    std::vector<std::int64_t> scheduled;
    while (q.executeStep()) {
        EXPECT_EQ(q.getColumn(0).getInt64(), static_cast<std::int64_t>(scheduled.size()));
        scheduled.push_back(q.getColumn(1).getInt64());
    }
    ASSERT_GE(scheduled.size(), 3u);
    // The study steps every 1000 ms: the schedule is exact, not drifting.
    for (std::size_t i = 1; i < scheduled.size(); ++i) {
        EXPECT_EQ(scheduled[i] - scheduled[i - 1], 1'000'000);
    }
}

TEST(WebSocket, GarbageGetsAnErrorAndTheConnectionStaysUp)
{
    const auto dir = temp_dir("ws");
    ServerProcess server(dir / "db.sqlite");
    boost::asio::io_context ioc;
    WsClient client(ioc, server.port());
    ASSERT_FALSE(client.read_until_type("welcome", 5s).empty());
    for (const std::string& bad : {std::string("not json"), std::string("{\"v\":1,\"type\":\"dance\"}"),
                                  std::string("{\"v\":1,\"type\":\"feedback\",\"seq\":\"x\"}"), feedback(9, 999999, 1)}) {
        client.send(bad);
        const json error = json::parse(client.read_until_type("error", 5s));
        EXPECT_FALSE(error["reason"].get<std::string>().empty());
    }
    EXPECT_FALSE(client.read_until_type("step", 5s).empty()); // still stepping
}

TEST(WebSocket, OversizedFrameClosesWith1009AndOthersAreStillServed)
{
    const auto dir = temp_dir("ws");
    ServerProcess server(dir / "db.sqlite");
    boost::asio::io_context ioc;
    WsClient bystander(ioc, server.port());
    ASSERT_FALSE(bystander.read_until_type("welcome", 5s).empty());
    const json first = json::parse(bystander.read_until_type("step", 5s));
    bystander.send(feedback(0, first["index"], 1));
    ASSERT_FALSE(bystander.read_until_type("ack", 5s).empty());

    boost::asio::io_context ioc2;
    WsClient attacker(ioc2, server.port());
    ASSERT_FALSE(attacker.read_until_type("welcome", 5s).empty());
    // Just over the 4 KiB limit; the server may close before taking it all.
    boost::beast::error_code ec;
    attacker.stream().write(boost::asio::buffer(std::string(8 * 1024, 'x')), ec);
    ec = {};
    for (int i = 0; i < 20 && !ec; ++i) {
        attacker.read(2s, ec);
    }
    // The close frame arrived (its code is recorded), whether or not the
    // client's answering close frame still found the socket open.
    EXPECT_TRUE(ec);
    EXPECT_EQ(attacker.stream().reason().code, websocket::close_code::too_big);

    EXPECT_FALSE(bystander.read_until_type("step", 5s).empty());
    EXPECT_EQ(http_get(server.port(), "/healthz").result(), boost::beast::http::status::ok);
    server.stop();
    SQLite::Database db(server.db_file().string(), SQLite::OPEN_READONLY);
    EXPECT_EQ(db.execAndGet("SELECT count(*) FROM feedback").getInt(), 1); // nothing stored was lost
}

TEST(WebSocket, AFloodIsClosedWithPolicyError)
{
    const auto dir = temp_dir("ws");
    ServerProcess server(dir / "db.sqlite");
    boost::asio::io_context ioc;
    WsClient client(ioc, server.port());
    ASSERT_FALSE(client.read_until_type("welcome", 5s).empty());
    boost::beast::error_code ec;
    for (int i = 0; i < 200; ++i) {
        client.stream().write(boost::asio::buffer(std::string("{}")), ec);
        if (ec) {
            break;
        }
    }
    for (int i = 0; i < 400 && !ec; ++i) {
        client.read(2s, ec);
    }
    EXPECT_TRUE(ec);
    EXPECT_EQ(client.stream().reason().code, websocket::close_code::policy_error);
}
