// Finding 5: rate limits reset on reconnect. The WebSocket token bucket was
// per connection, so reconnecting in a loop stored 2,368 presses a second
// for one participant. Here one participant's page reconnects as fast as it
// can for 3 s and sends a burst of presses on every connection: what is
// stored stays within one bucket (40 at once, 20 a second after), and
// reconnects faster than the page's own back-off (250 ms and up,
// web/js/training/connection.js) are refused with 1013 while the page's own
// pace is not.
#include "fault_support.hpp"
#include "study_walk.hpp"

#include <SQLiteCpp/Database.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <thread>

using namespace clicker::testing;
using namespace clicker::fault;
using namespace std::chrono_literals;
namespace websocket = boost::beast::websocket;
using nlohmann::json;

namespace {

// The step the page shows after a (re)connect: the welcome's, or the next step's.
std::optional<std::int64_t> shown_step(WsClient& c)
{
    const std::string welcome = c.read_until_type("welcome", 20s);
    if (welcome.empty()) {
        return std::nullopt;
    }
    const auto step = json::parse(welcome)["step"].get<std::int64_t>();
    if (step >= 0) {
        return step;
    }
    const std::string next = c.read_until_type("step", 20s);
    return next.empty() ? std::nullopt : std::optional<std::int64_t>(json::parse(next)["index"].get<std::int64_t>());
}

std::string press(std::int64_t seq, std::int64_t step)
{
    return json{{"v", 1}, {"type", "feedback"}, {"seq", seq}, {"step", step}, {"value", 1}, {"input", "key"}, {"t", 1.0}}
        .dump();
}

} // namespace

TEST(ParticipantRate, ReconnectingDoesNotRefillThePressBucket)
{
    const auto dir = temp_dir("fault-rate");
    ServerProcess server(dir / "db.sqlite", {"--study", one_block_study().string()});
    const std::string cookie = walk_to_training(server.port());
    boost::asio::io_context ioc;
    {
        // The first connection waits for the learner to be ready.
        WsClient first(ioc, server.port(), cookie);
        ASSERT_TRUE(shown_step(first).has_value());
    }
    std::int64_t seq = 0;
    int connections = 0;
    int refused_too_fast = 0;
    const auto started = std::chrono::steady_clock::now();
    while (std::chrono::steady_clock::now() - started < 3s) {
        try {
            WsClient c(ioc, server.port(), cookie);
            const auto step = shown_step(c);
            if (!step) {
                refused_too_fast += c.stream().reason().code == websocket::close_code::try_again_later;
                continue;
            }
            ++connections;
            for (int i = 0; i < 40; ++i) {
                c.send(press(seq++, *step));
            }
        } catch (const std::exception&) {
            // the server closed the connection while the presses went out
        }
    }
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    EXPECT_EQ(server.stop(), 0);
    SQLite::Database db(server.db_file().string(), SQLite::OPEN_READONLY);
    const int stored = db.execAndGet("SELECT COUNT(*) FROM training_feedback").getInt();
    // One bucket for the whole run, however many connections it took.
    EXPECT_LE(stored, 40 + static_cast<int>(20.0 * elapsed) + 5)
        << connections << " connections, " << seq << " presses sent, " << elapsed << " s";
    EXPECT_GT(refused_too_fast, 0) << connections << " connections";
}

TEST(ParticipantRate, AReconnectFasterThanThePagesBackOffIsRefusedButThePagesOwnIsNot)
{
    const auto dir = temp_dir("fault-rate");
    ServerProcess server(dir / "db.sqlite", {"--study", one_block_study().string()});
    const std::string cookie = walk_to_training(server.port());
    boost::asio::io_context ioc;
    {
        WsClient first(ioc, server.port(), cookie);
        ASSERT_TRUE(shown_step(first).has_value());
    }
    // Reconnecting at once, again and again: refused within a few tries.
    bool refused = false;
    for (int i = 0; i < 8 && !refused; ++i) {
        WsClient c(ioc, server.port(), cookie);
        if (!shown_step(c)) {
            refused = c.stream().reason().code == websocket::close_code::try_again_later;
        }
    }
    EXPECT_TRUE(refused);
    // The page's own pace after a drop: its first delay (250 ms) and up.
    for (int i = 0; i < 3; ++i) {
        std::this_thread::sleep_for(300ms);
        WsClient c(ioc, server.port(), cookie);
        EXPECT_TRUE(shown_step(c).has_value()) << "reconnect " << i << " after 300 ms";
    }
}
