#include "server/http/client_address.hpp"

#include <algorithm>

namespace clicker::web {

namespace {

// IPv4-mapped IPv6 (::ffff:a.b.c.d) compares as its IPv4 address.
boost::asio::ip::address plain(const boost::asio::ip::address& a)
{
    if (a.is_v6() && a.to_v6().is_v4_mapped()) {
        return boost::asio::ip::make_address_v4(boost::asio::ip::v4_mapped, a.to_v6());
    }
    return a;
}

bool is_trusted(const boost::asio::ip::address& a, const std::vector<boost::asio::ip::address>& trusted)
{
    const auto p = plain(a);
    return std::any_of(trusted.begin(), trusted.end(), [&](const auto& t) { return plain(t) == p; });
}

std::string_view trimmed(std::string_view s)
{
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) {
        s.remove_prefix(1);
    }
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) {
        s.remove_suffix(1);
    }
    return s;
}

} // namespace

std::string client_address(const boost::asio::ip::address& peer, std::string_view forwarded_for,
                           const std::vector<boost::asio::ip::address>& trusted_proxies)
{
    if (!is_trusted(peer, trusted_proxies)) {
        return plain(peer).to_string();
    }
    // From the right: the first entry that is not one of our proxies.
    while (!forwarded_for.empty()) {
        const auto comma = forwarded_for.rfind(',');
        const std::string_view entry = trimmed(comma == std::string_view::npos ? forwarded_for
                                                                                : forwarded_for.substr(comma + 1));
        forwarded_for = comma == std::string_view::npos ? std::string_view{} : forwarded_for.substr(0, comma);
        boost::system::error_code ec;
        const auto address = boost::asio::ip::make_address(std::string(entry), ec);
        if (ec) {
            break; // not an address: what the proxy saw is the best we know
        }
        if (!is_trusted(address, trusted_proxies)) {
            return plain(address).to_string();
        }
    }
    return plain(peer).to_string();
}

} // namespace clicker::web
