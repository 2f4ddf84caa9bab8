// Small writes must not wait for the peer's delayed ACK (Nagle's algorithm:
// about 40 ms on Linux). Without TCP_NODELAY on the accepted sockets every
// request after the first on a kept-alive connection took ~43 ms, and a
// step sent right after a ping could wait as long, inside the very
// intervals a study manipulates. These tests measure, but only assert what
// separates "no stall" from "a 40 ms stall" with a wide margin (a loaded CI
// box adds scheduling delays of a few ms, never a stall on every exchange):
// the median of 20 kept-alive requests under 20 ms, and a ping and the step
// sent in the same instant arriving within 25 ms of each other, every time.
#include "server_process.hpp"
#include "study_walk.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <vector>

using namespace clicker::testing;
using namespace std::chrono_literals;
namespace http = boost::beast::http;
using nlohmann::json;

namespace {

double ms_since(std::chrono::steady_clock::time_point t)
{
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}

} // namespace

TEST(NoDelay, KeptAliveRequestsAnswerWithoutTheDelayedAckStall)
{
    const auto dir = temp_dir("no-delay");
    ServerProcess server(dir / "db.sqlite");
    boost::asio::io_context ioc;
    boost::beast::tcp_stream stream(ioc);
    stream.connect({boost::asio::ip::make_address("127.0.0.1"), server.port()});
    boost::beast::flat_buffer buffer;
    std::vector<double> times;
    for (int i = 0; i < 21; ++i) {
        // A GET and a POST, as a page's API calls alternate.
        http::request<http::string_body> req{i % 2 ? http::verb::post : http::verb::get,
                                             i % 2 ? "/api/participants" : "/healthz", 11};
        req.set(http::field::host, "127.0.0.1");
        req.keep_alive(true);
        if (i % 2) {
            req.set(http::field::content_type, "application/json");
            req.body() = R"({"query":""})";
        }
        req.prepare_payload();
        const auto started = std::chrono::steady_clock::now();
        http::write(stream, req);
        http::response<http::string_body> res;
        http::read(stream, buffer, res);
        ASSERT_EQ(res.result_int(), 200U) << res.body();
        ASSERT_TRUE(res.keep_alive());
        if (i > 0) { // the first, on a fresh connection, never stalled
            times.push_back(ms_since(started));
        }
    }
    std::sort(times.begin(), times.end());
    const double median = times[times.size() / 2];
    std::cout << "20 kept-alive requests: median " << median << " ms, max " << times.back() << " ms\n";
    EXPECT_LT(median, 20.0);
}

TEST(NoDelay, AStepSentWithAPingIsNotHeldBackBehindIt)
{
    const auto dir = temp_dir("no-delay");
    // Steps every second, pings every two: every second step is due when a
    // ping is, and the session sends both at once. The page below answers
    // nothing (no pong, no render ack), so nothing of its own carries an ACK.
    ServerProcess server(dir / "db.sqlite", {"--study", one_block_study_at(dir, 1000).string()});
    const std::string cookie = walk_to_training(server.port());
    boost::asio::io_context ioc;
    WsClient client(ioc, server.port(), cookie);
    struct Arrival {
        std::string type;
        double at_ms;
    };
    std::vector<Arrival> arrivals;
    const auto started = std::chrono::steady_clock::now();
    int steps = 0;
    while (steps < 8) {
        boost::beast::error_code ec;
        const std::string text = client.read(10s, ec);
        ASSERT_FALSE(ec) << ec.message();
        const std::string type = json::parse(text)["type"];
        arrivals.push_back({type, ms_since(started)});
        steps += type == "step";
    }
    // Pair each ping (after the first, which rides with the welcome) with the nearest step.
    int pairs = 0;
    double widest = 0;
    bool first_ping = true;
    for (const auto& a : arrivals) {
        if (a.type != "ping") {
            continue;
        }
        if (first_ping) {
            first_ping = false;
            continue;
        }
        double nearest = 1e9;
        for (const auto& b : arrivals) {
            if (b.type == "step") {
                nearest = std::min(nearest, std::abs(b.at_ms - a.at_ms));
            }
        }
        widest = std::max(widest, nearest);
        ++pairs;
    }
    std::cout << pairs << " pings sent with a step: widest gap " << widest << " ms\n";
    ASSERT_GE(pairs, 2);
    EXPECT_LT(widest, 25.0);
}
