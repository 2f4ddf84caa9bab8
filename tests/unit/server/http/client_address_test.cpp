// The address per-address limits count: the peer, or behind a trusted proxy
// the last forwarded address that is not a proxy of ours.
#include "server/http/client_address.hpp"

#include <gtest/gtest.h>

using boost::asio::ip::make_address;
using clicker::web::client_address;

namespace {
const std::vector<boost::asio::ip::address> loopback{make_address("127.0.0.1"), make_address("::1")};
}

TEST(ClientAddress, AnUntrustedPeerIsTheClientWhateverItForwards)
{
    EXPECT_EQ(client_address(make_address("203.0.113.5"), "198.51.100.7", loopback), "203.0.113.5");
    EXPECT_EQ(client_address(make_address("203.0.113.5"), "", loopback), "203.0.113.5");
}

TEST(ClientAddress, BehindATrustedProxyTheLastForwardedAddressCounts)
{
    EXPECT_EQ(client_address(make_address("127.0.0.1"), "198.51.100.7", loopback), "198.51.100.7");
    // The client wrote the first entry itself; the proxy appended the real one.
    EXPECT_EQ(client_address(make_address("127.0.0.1"), "10.9.9.9, 198.51.100.7", loopback), "198.51.100.7");
    // Our own proxies on the way are skipped.
    EXPECT_EQ(client_address(make_address("::1"), "198.51.100.7, 127.0.0.1", loopback), "198.51.100.7");
    // IPv4-mapped addresses count as IPv4.
    EXPECT_EQ(client_address(make_address("::ffff:127.0.0.1"), " 2001:db8::1 ", loopback), "2001:db8::1");
}

TEST(ClientAddress, WithoutAReadableForwardedAddressTheProxyIsTheClient)
{
    EXPECT_EQ(client_address(make_address("127.0.0.1"), "", loopback), "127.0.0.1");
    EXPECT_EQ(client_address(make_address("127.0.0.1"), "not an address", loopback), "127.0.0.1");
    EXPECT_EQ(client_address(make_address("127.0.0.1"), "198.51.100.7, junk", loopback), "127.0.0.1");
}
