#pragma once
// Accepts TCP connections; each gets its own strand and an HttpSession, once
// the ConnectionTable admits it. After an accept error (out of descriptors,
// above all) it closes some idle connections and waits a moment before it
// tries again, rather than failing in a tight loop; that log line and the
// refusals are rate-limited.

#include "server/net/beast.hpp"
#include "server/logging/log_throttle.hpp"

#include <memory>

namespace clicker::net {

struct ServerContext;

class Listener : public std::enable_shared_from_this<Listener> {
public:
    // Throws boost::system::system_error if the endpoint cannot be bound.
    Listener(asio::io_context& ioc, const tcp::endpoint& endpoint, ServerContext& context);

    void run();
    [[nodiscard]] tcp::endpoint local_endpoint() const { return acceptor_.local_endpoint(); }

private:
    void do_accept();
    void on_accept(error_code ec, tcp::socket socket);
    void admit(tcp::socket socket);

    asio::io_context& ioc_;
    tcp::acceptor acceptor_;
    asio::steady_timer backoff_;
    ServerContext& context_;
    logging::LogThrottle accept_errors_;
    logging::LogThrottle refusals_;
};

} // namespace clicker::net
