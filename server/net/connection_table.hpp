#pragma once
// Who holds which connection: the cap on open connections (derived from the
// open-file limit, net/open_files.hpp), the cap per client address, and the
// connections that only wait for a request header, longest-waiting first.
// A full server closes the longest-waiting of those for a newcomer instead
// of refusing it, so idle sockets (an attacker's, or the leftovers of
// descriptor exhaustion) cannot lock everyone else out. Thread-safe: the
// listener admits, each connection's strand marks itself idle or busy.

#include "server/net/beast.hpp"
#include "server/net/limits.hpp"

#include <atomic>
#include <cstdint>
#include <list>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

namespace clicker::net {

// A connection the table may close for a newcomer while it waits for a request.
class Evictable {
public:
    virtual ~Evictable() = default;
    // Called from any thread; closes the connection on its own strand.
    virtual void evict() = 0;

protected:
    Evictable() = default;
    Evictable(const Evictable&) = default;
    Evictable& operator=(const Evictable&) = default;
};

struct ConnectionPolicy {
    std::size_t max_connections = 4096;
    std::size_t per_address = limits::connections_per_address;
    // Trusted reverse proxies (by default the loopback addresses: the local
    // Caddy of deploy/): every client behind one shares its address, so the
    // per-address cap does not apply to them.
    std::vector<asio::ip::address> trusted_proxies;
};

class ConnectionTable;

// One admitted connection's place in the table; released when destroyed.
// Moves with the socket from the HTTP session to the WebSocket session.
class ConnectionSlot {
public:
    ConnectionSlot() = default;
    ~ConnectionSlot();
    ConnectionSlot(ConnectionSlot&& other) noexcept;
    ConnectionSlot& operator=(ConnectionSlot&& other) noexcept;
    ConnectionSlot(const ConnectionSlot&) = delete;
    ConnectionSlot& operator=(const ConnectionSlot&) = delete;

    // Waiting for a request header: may be evicted for a newcomer.
    void idle(std::weak_ptr<Evictable> connection);
    // Reading a request, answering it, or a WebSocket: never evicted.
    void busy();
    // The client's address as text ("127.0.0.1", "2001:db8::1").
    [[nodiscard]] const std::string& address() const { return address_; }

private:
    friend class ConnectionTable;
    ConnectionSlot(ConnectionTable* table, std::uint64_t id, std::string address)
        : table_(table), id_(id), address_(std::move(address))
    {
    }
    void release();

    ConnectionTable* table_ = nullptr;
    std::uint64_t id_ = 0;
    std::string address_;
};

enum class Refusal { none, address_full, server_full };

struct Admission {
    std::optional<ConnectionSlot> slot;
    Refusal refusal = Refusal::none;
    bool evicted = false; // an idle connection was closed to make room
};

class ConnectionTable {
public:
    // `open_counter` mirrors the number of open connections (ServerCounters).
    explicit ConnectionTable(std::atomic<std::int64_t>& open_counter) : open_counter_(open_counter) {}
    ConnectionTable(const ConnectionTable&) = delete;
    ConnectionTable& operator=(const ConnectionTable&) = delete;

    // Set before the listener starts.
    void configure(ConnectionPolicy policy);
    [[nodiscard]] const ConnectionPolicy& policy() const { return policy_; }

    [[nodiscard]] Admission admit(const asio::ip::address& peer);
    // Closes up to `n` of the longest-idle connections; returns how many.
    std::size_t evict_idle(std::size_t n);

    [[nodiscard]] std::size_t open() const;
    [[nodiscard]] std::size_t idle() const;

private:
    friend class ConnectionSlot;
    using IdleList = std::list<std::pair<std::uint64_t, std::weak_ptr<Evictable>>>;

    void release(std::uint64_t id, const std::string& address);
    void set_idle(std::uint64_t id, std::weak_ptr<Evictable> connection);
    void set_busy(std::uint64_t id);
    // Takes up to `n` live idle connections off the list (with the mutex held).
    std::vector<std::shared_ptr<Evictable>> take_idle_locked(std::size_t n);
    [[nodiscard]] bool trusted(const asio::ip::address& a) const;

    std::atomic<std::int64_t>& open_counter_;
    ConnectionPolicy policy_;
    mutable std::mutex mutex_;
    std::size_t open_ = 0;
    std::uint64_t next_id_ = 1;
    std::map<std::string, std::size_t> per_address_;
    IdleList idle_; // oldest first
    std::unordered_map<std::uint64_t, IdleList::iterator> idle_at_;
};

// An IPv4-mapped IPv6 address as the IPv4 address it is; others unchanged.
[[nodiscard]] asio::ip::address normalised(const asio::ip::address& a);

} // namespace clicker::net
