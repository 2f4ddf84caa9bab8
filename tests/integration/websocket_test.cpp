// The training socket against a real `clicker serve`: the upgrade names the
// participant by cookie, and a connection without one is refused with a
// close code and a reason the page can show. (The session itself, its
// attribution, timing, resume and rebuild are tested in virtual time in
// tests/unit/server/session; whole blocks over the wire, with a participant
// cookie, a dropped connection and a killed server, in tests/integration/training.)
#include "server_process.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

using namespace clicker::testing;
using namespace std::chrono_literals;
namespace websocket = boost::beast::websocket;

namespace {

TEST(WebSocket, WithoutAParticipantTheUpgradeIsClosedWithAReason)
{
    const auto dir = temp_dir("ws");
    ServerProcess server(dir / "db.sqlite");
    boost::asio::io_context ioc;
    WsClient client(ioc, server.port());
    boost::beast::error_code ec;
    const std::string text = client.read(20s, ec);
    EXPECT_TRUE(text.empty());
    EXPECT_EQ(ec, websocket::error::closed);
    EXPECT_EQ(client.stream().reason().code, 4001);
    EXPECT_NE(std::string(client.stream().reason().reason.c_str()).find("no participant"), std::string::npos);
}

} // namespace
