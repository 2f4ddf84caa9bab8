#include "server/net/connection_table.hpp"

#include <algorithm>

namespace clicker::net {

asio::ip::address normalised(const asio::ip::address& a)
{
    if (a.is_v6() && a.to_v6().is_v4_mapped()) {
        return asio::ip::make_address_v4(asio::ip::v4_mapped, a.to_v6());
    }
    return a;
}

ConnectionSlot::~ConnectionSlot() { release(); }

ConnectionSlot::ConnectionSlot(ConnectionSlot&& other) noexcept
    : table_(other.table_), id_(other.id_), address_(std::move(other.address_))
{
    other.table_ = nullptr;
}

ConnectionSlot& ConnectionSlot::operator=(ConnectionSlot&& other) noexcept
{
    if (this != &other) {
        release();
        table_ = other.table_;
        id_ = other.id_;
        address_ = std::move(other.address_);
        other.table_ = nullptr;
    }
    return *this;
}

void ConnectionSlot::idle(std::weak_ptr<Evictable> connection)
{
    if (table_) {
        table_->set_idle(id_, std::move(connection));
    }
}

void ConnectionSlot::busy()
{
    if (table_) {
        table_->set_busy(id_);
    }
}

void ConnectionSlot::release()
{
    if (table_) {
        table_->release(id_, address_);
        table_ = nullptr;
    }
}

void ConnectionTable::configure(ConnectionPolicy policy)
{
    for (auto& a : policy.trusted_proxies) {
        a = normalised(a);
    }
    policy_ = std::move(policy);
}

bool ConnectionTable::trusted(const asio::ip::address& a) const
{
    return std::find(policy_.trusted_proxies.begin(), policy_.trusted_proxies.end(), a) !=
           policy_.trusted_proxies.end();
}

Admission ConnectionTable::admit(const asio::ip::address& peer)
{
    const asio::ip::address address = normalised(peer);
    std::string key = address.to_string();
    Admission out;
    std::vector<std::shared_ptr<Evictable>> evict;
    {
        std::lock_guard lock(mutex_);
        const bool capped = !trusted(address);
        if (capped) {
            const auto it = per_address_.find(key);
            if (it != per_address_.end() && it->second >= policy_.per_address) {
                out.refusal = Refusal::address_full;
                return out;
            }
        }
        if (open_ >= policy_.max_connections) {
            evict = take_idle_locked(1);
            if (evict.empty()) {
                out.refusal = Refusal::server_full;
                return out;
            }
            out.evicted = true;
        }
        ++open_;
        ++per_address_[key];
        open_counter_.store(static_cast<std::int64_t>(open_));
        out.slot = ConnectionSlot(this, next_id_++, std::move(key));
    }
    for (const auto& e : evict) {
        e->evict();
    }
    return out;
}

std::size_t ConnectionTable::evict_idle(std::size_t n)
{
    std::vector<std::shared_ptr<Evictable>> evict;
    {
        std::lock_guard lock(mutex_);
        evict = take_idle_locked(n);
    }
    for (const auto& e : evict) {
        e->evict();
    }
    return evict.size();
}

std::vector<std::shared_ptr<Evictable>> ConnectionTable::take_idle_locked(std::size_t n)
{
    std::vector<std::shared_ptr<Evictable>> taken;
    while (taken.size() < n && !idle_.empty()) {
        auto [id, weak] = std::move(idle_.front());
        idle_.pop_front();
        idle_at_.erase(id);
        if (auto live = weak.lock()) {
            taken.push_back(std::move(live));
        }
    }
    return taken;
}

void ConnectionTable::release(std::uint64_t id, const std::string& address)
{
    std::lock_guard lock(mutex_);
    if (const auto it = idle_at_.find(id); it != idle_at_.end()) {
        idle_.erase(it->second);
        idle_at_.erase(it);
    }
    if (const auto it = per_address_.find(address); it != per_address_.end() && --it->second == 0) {
        per_address_.erase(it);
    }
    --open_;
    open_counter_.store(static_cast<std::int64_t>(open_));
}

void ConnectionTable::set_idle(std::uint64_t id, std::weak_ptr<Evictable> connection)
{
    std::lock_guard lock(mutex_);
    if (const auto it = idle_at_.find(id); it != idle_at_.end()) {
        idle_.erase(it->second);
    }
    idle_at_[id] = idle_.insert(idle_.end(), {id, std::move(connection)});
}

void ConnectionTable::set_busy(std::uint64_t id)
{
    std::lock_guard lock(mutex_);
    if (const auto it = idle_at_.find(id); it != idle_at_.end()) {
        idle_.erase(it->second);
        idle_at_.erase(it);
    }
}

std::size_t ConnectionTable::open() const
{
    std::lock_guard lock(mutex_);
    return open_;
}

std::size_t ConnectionTable::idle() const
{
    std::lock_guard lock(mutex_);
    return idle_.size();
}

} // namespace clicker::net
