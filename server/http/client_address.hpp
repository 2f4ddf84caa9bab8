#pragma once
// Who a request comes from, for the per-address limits (new participants,
// sign-ins). The socket's peer, unless that peer is a trusted reverse proxy:
// then the last address in X-Forwarded-For that is not itself a trusted
// proxy (a proxy appends the address it saw; anything further left the
// client could have written). Whatever cannot be read as an address is ignored.

#include <boost/asio/ip/address.hpp>

#include <string>
#include <string_view>
#include <vector>

namespace clicker::web {

[[nodiscard]] std::string client_address(const boost::asio::ip::address& peer, std::string_view forwarded_for,
                                         const std::vector<boost::asio::ip::address>& trusted_proxies);

} // namespace clicker::web
