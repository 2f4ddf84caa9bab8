// Finding 7: rejected sign-ins are written. Every rate-limited sign-in wrote
// a researcher_sign_ins row and a log line (2,673 a second with no
// credentials), and every attempt within the limits queued a password hash
// on the researcher pool, so a flood delayed a real sign-in by seconds (2.9 s
// measured). Here: 2,000 refused attempts leave a handful of rows, one
// summary row and a short log; and while one address floods the sign-in
// with fresh names, a researcher elsewhere still signs in promptly.
#include "fault_support.hpp"

#include <SQLiteCpp/Database.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <atomic>
#include <thread>

using namespace clicker::testing;
using namespace clicker::fault;
using namespace std::chrono_literals;
namespace http = boost::beast::http;

namespace {

const std::string password = "a long enough password";

std::filesystem::path db_with_alice(const std::filesystem::path& dir)
{
    const auto file = dir / "db.sqlite";
    add_researcher(file, "alice", password);
    return file;
}

http::request<http::string_body> sign_in_request(unsigned short port, const std::string& name, const std::string& pw,
                                                 const std::string& client)
{
    http::request<http::string_body> req{http::verb::post, "/api/researcher/sign-in", 11};
    req.set(http::field::host, "127.0.0.1:" + std::to_string(port));
    req.set(http::field::content_type, "application/json");
    req.set("X-Forwarded-For", client);
    req.body() = nlohmann::json{{"name", name}, {"password", pw}}.dump();
    req.prepare_payload();
    return req;
}

// One sign-in attempt on a fresh connection; the peer is loopback (the local
// proxy), so the client address is the X-Forwarded-For entry. 0: no answer
// within 20 s.
unsigned sign_in(unsigned short port, const std::string& name, const std::string& pw, const std::string& client)
{
    boost::asio::io_context ioc;
    boost::beast::tcp_stream stream(ioc);
    stream.connect({boost::asio::ip::make_address("127.0.0.1"), port});
    auto req = sign_in_request(port, name, pw, client);
    boost::beast::flat_buffer buffer;
    http::response<http::string_body> res;
    unsigned status = 0;
    stream.expires_after(20s);
    http::async_write(stream, req, [&](boost::beast::error_code ec, std::size_t) {
        if (!ec) {
            http::async_read(stream, buffer, res, [&](boost::beast::error_code rec, std::size_t) {
                status = rec ? 0 : res.result_int();
            });
        }
    });
    ioc.run();
    return status;
}

// An attempt sent without waiting for its answer, as a flood does.
void fire(unsigned short port, const std::string& name, const std::string& client)
{
    boost::asio::io_context ioc;
    boost::asio::ip::tcp::socket socket(ioc);
    socket.connect({boost::asio::ip::make_address("127.0.0.1"), port});
    http::write(socket, sign_in_request(port, name, "whatever it is", client));
}

} // namespace

TEST(SignInFlood, RefusedAttemptsAreCountedInMemoryNotWrittenOneByOne)
{
    const auto dir = temp_dir("fault-sign-in");
    ServerProcess server(db_with_alice(dir));
    const std::size_t log_before = server.output().bytes();
    int refused = 0;
    for (int i = 0; i < 2000; ++i) {
        const unsigned status = sign_in(server.port(), "alice", "guess " + std::to_string(i), "203.0.113.7");
        refused += status == 429 || status == 503;
    }
    EXPECT_GE(refused, 1990);
    EXPECT_EQ(server.stop(), 0);
    const std::size_t log_bytes = server.output().bytes() - log_before;
    EXPECT_LT(log_bytes, 20u * 1024u) << server.output().tail().substr(0, 3000);
    SQLite::Database db(server.db_file().string(), SQLite::OPEN_READONLY);
    // The few attempts that reached the password check, one row each.
    EXPECT_LE(db.execAndGet("SELECT COUNT(*) FROM researcher_sign_ins").getInt(), 3);
    // The refusals: one summary row (the server flushed it as it stopped).
    ASSERT_TRUE(db.tableExists("researcher_sign_in_refusals"));
    SQLite::Statement q(db, "SELECT refused, addresses, names, top_address FROM researcher_sign_in_refusals");
    ASSERT_TRUE(q.executeStep());
    EXPECT_EQ(q.getColumn(0).getInt(), refused);
    EXPECT_EQ(q.getColumn(1).getInt(), 1);
    EXPECT_EQ(q.getColumn(2).getInt(), 1);
    EXPECT_EQ(q.getColumn(3).getString(), "203.0.113.7");
    EXPECT_FALSE(q.executeStep());
}

TEST(SignInFlood, AFloodOfPasswordChecksCannotDelayARealSignIn)
{
    const auto dir = temp_dir("fault-sign-in");
    ServerProcess server(db_with_alice(dir));
    // What one sign-in costs on this machine now (the hash dominates).
    const auto t0 = std::chrono::steady_clock::now();
    ASSERT_EQ(sign_in(server.port(), "alice", password, "198.51.100.20"), 200u);
    const double alone = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    // One address sends fresh names every 2 ms without waiting for the
    // answers: each name is new to the per-name limit, so each would cost a
    // password hash.
    std::atomic<bool> stop{false};
    std::atomic<int> sent{0};
    std::thread flood([&] {
        for (int i = 0; !stop; ++i) {
            try {
                fire(server.port(), "guest" + std::to_string(i), "203.0.113.9");
                ++sent;
            } catch (const std::exception&) {
            }
            std::this_thread::sleep_for(2ms);
        }
    });
    std::this_thread::sleep_for(1500ms);
    const auto t1 = std::chrono::steady_clock::now();
    const unsigned status = sign_in(server.port(), "alice", password, "198.51.100.21");
    const double during = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
    stop = true;
    flood.join();
    EXPECT_EQ(status, 200u);
    // At most the check running when it came, and its own.
    EXPECT_LT(during, 1.0 + 3.0 * alone) << "alone " << alone << " s; " << sent << " flood requests";
}
