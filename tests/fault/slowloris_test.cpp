// Finding 6: slowloris. 4,096 half-open sockets opened in 0.2 s locked
// everyone else out for 30 s (the connection cap was a constant 4,096 and a
// request had 30 s for header and body together). Here one address opens
// 4,096 sockets that each send part of a request header: everyone else
// (another address, the local proxy's) still gets /healthz within 2 s, and
// the log stays small. And a header trickled byte by byte is closed at its
// own deadline (about 10 s), while a request whose header came at once may
// take longer over its body.
#include "fault_support.hpp"

#include <boost/asio/write.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <gtest/gtest.h>

#include <thread>

using namespace clicker::testing;
using namespace clicker::fault;
using namespace std::chrono_literals;
namespace asio = boost::asio;

TEST(Slowloris, HalfOpenSocketsFromOneAddressLockNobodyElseOut)
{
    constexpr std::size_t sockets = 4096;
    ASSERT_GE(raise_own_open_file_limit(), sockets + 300) << "this test holds 4,096 sockets itself";
    const auto dir = temp_dir("fault-slowloris");
    ServerProcess server(dir / "db.sqlite");
    const std::size_t log_before = server.output().bytes();
    asio::io_context ioc;
    auto held = idle_connections(ioc, server.port(), sockets, "127.0.0.2");
    ASSERT_EQ(held.size(), sockets);
    const std::string partial = "GET / HTTP/1.1\r\nHost: 127.0.0.1\r\nX-Slow: ";
    for (auto& s : held) {
        boost::system::error_code ec;
        asio::write(s, asio::buffer(partial), ec); // a refused socket may be closed already
    }
    for (const std::string source : {"127.0.0.3", "127.0.0.1"}) {
        for (int i = 0; i < 3; ++i) {
            const auto probe = healthz_seconds(server.port(), 2s, source);
            EXPECT_TRUE(probe.has_value()) << "from " << source;
            std::this_thread::sleep_for(300ms);
        }
    }
    EXPECT_LT(server.output().bytes() - log_before, 1024u * 1024u);
}

TEST(Slowloris, AHeaderTrickledPastItsDeadlineIsClosedWhileASlowBodyHasItsOwn)
{
    const auto dir = temp_dir("fault-slowloris");
    ServerProcess server(dir / "db.sqlite");
    asio::io_context ioc;
    // The slow body: the whole header at once, the body 12 s later.
    auto body_socket = connect_from(ioc, server.port());
    const std::string header = "POST /healthz HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Length: 4\r\n\r\n";
    asio::write(body_socket, asio::buffer(header));
    // The slow header: one byte a second.
    auto header_socket = connect_from(ioc, server.port());
    asio::write(header_socket, asio::buffer(std::string("GET /healthz HTTP/1.1\r\nX-Slow: ")));
    const auto started = std::chrono::steady_clock::now();
    std::optional<double> closed_after;
    bool body_checked = false;
    while (std::chrono::steady_clock::now() - started < 20s && (!closed_after || !body_checked)) {
        if (!closed_after) {
            boost::system::error_code ec;
            asio::write(header_socket, asio::buffer(std::string("a")), ec);
            if (ec || closed_by_peer(ioc, header_socket, 1s)) {
                closed_after = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
            }
        } else {
            std::this_thread::sleep_for(200ms);
        }
        if (!body_checked && std::chrono::steady_clock::now() - started > 12s) {
            body_checked = true;
            asio::write(body_socket, asio::buffer(std::string("abcd")));
            boost::beast::flat_buffer buffer;
            boost::beast::http::response<boost::beast::http::string_body> res;
            boost::system::error_code read_ec;
            boost::beast::http::read(body_socket, buffer, res, read_ec);
            EXPECT_FALSE(read_ec) << "a body 12 s after its header was cut off: " << read_ec.message();
            EXPECT_EQ(res.result(), boost::beast::http::status::method_not_allowed); // read whole, then answered
        }
    }
    ASSERT_TRUE(closed_after.has_value()) << "a header trickled for 20 s was still being read";
    EXPECT_GE(*closed_after, 8.0);
    EXPECT_LE(*closed_after, 16.0);
}
