// The connection table: the per-address cap (not for trusted proxies), the
// cap on all connections, and the longest-idle connection closed for a
// newcomer when the server is full (never a busy one).
#include "server/net/connection_table.hpp"

#include <gtest/gtest.h>

using namespace clicker::net;

namespace {

struct Idle final : Evictable {
    int evictions = 0;
    void evict() override { ++evictions; }
};

asio::ip::address ip(const char* text) { return asio::ip::make_address(text); }

} // namespace

TEST(ConnectionTable, OneAddressIsCappedButATrustedProxyIsNot)
{
    std::atomic<std::int64_t> open{0};
    ConnectionTable table(open);
    table.configure({100, 2, {ip("127.0.0.1")}});
    auto a = table.admit(ip("192.0.2.1"));
    auto b = table.admit(ip("192.0.2.1"));
    auto c = table.admit(ip("192.0.2.1"));
    EXPECT_TRUE(a.slot && b.slot);
    EXPECT_FALSE(c.slot);
    EXPECT_EQ(c.refusal, Refusal::address_full);
    // An IPv4-mapped IPv6 peer is the same address.
    EXPECT_EQ(table.admit(ip("::ffff:192.0.2.1")).refusal, Refusal::address_full);
    EXPECT_TRUE(table.admit(ip("192.0.2.2")).slot);
    std::vector<ConnectionSlot> proxied;
    for (int i = 0; i < 10; ++i) {
        auto p = table.admit(ip("127.0.0.1"));
        ASSERT_TRUE(p.slot);
        proxied.push_back(std::move(*p.slot));
    }
    EXPECT_EQ(open.load(), 12);
    a.slot.reset();
    EXPECT_TRUE(table.admit(ip("192.0.2.1")).slot) << "a released slot frees the address";
    proxied.clear();
    EXPECT_EQ(table.open(), 1u); // b
}

TEST(ConnectionTable, AFullServerClosesTheLongestIdleConnectionForANewcomer)
{
    std::atomic<std::int64_t> open{0};
    ConnectionTable table(open);
    table.configure({3, 64, {}});
    auto first = std::make_shared<Idle>();
    auto second = std::make_shared<Idle>();
    auto a = table.admit(ip("192.0.2.1"));
    auto b = table.admit(ip("192.0.2.2"));
    auto c = table.admit(ip("192.0.2.3"));
    c.slot->busy(); // answering a request, or a WebSocket
    b.slot->idle(second);
    a.slot->idle(first); // a went idle last, but b waits longer
    auto d = table.admit(ip("192.0.2.4"));
    ASSERT_TRUE(d.slot);
    EXPECT_TRUE(d.evicted);
    EXPECT_EQ(second->evictions, 1);
    EXPECT_EQ(first->evictions, 0);
    // b is evicted but still counted until its session goes; a is next.
    auto e = table.admit(ip("192.0.2.5"));
    EXPECT_TRUE(e.slot);
    EXPECT_EQ(first->evictions, 1);
    // Nobody idle is left: a newcomer is refused.
    EXPECT_EQ(table.admit(ip("192.0.2.6")).refusal, Refusal::server_full);
    EXPECT_EQ(c.slot->address(), "192.0.2.3");
}

TEST(ConnectionTable, EvictIdleClosesOnlyLiveIdleConnectionsOldestFirst)
{
    std::atomic<std::int64_t> open{0};
    ConnectionTable table(open);
    table.configure({100, 64, {}});
    std::vector<std::shared_ptr<Idle>> idle;
    std::vector<ConnectionSlot> slots;
    for (int i = 0; i < 5; ++i) {
        idle.push_back(std::make_shared<Idle>());
        auto s = table.admit(ip("192.0.2.1"));
        s.slot->idle(idle.back());
        slots.push_back(std::move(*s.slot));
    }
    idle[0].reset(); // gone before anyone evicted it
    slots[1].busy();
    EXPECT_EQ(table.evict_idle(2), 2u);
    EXPECT_EQ(idle[2]->evictions, 1);
    EXPECT_EQ(idle[3]->evictions, 1);
    EXPECT_EQ(idle[4]->evictions, 0);
    EXPECT_EQ(table.idle(), 1u);
}
