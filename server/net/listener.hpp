#pragma once
// Accepts TCP connections; each gets its own strand and an HttpSession.

#include "server/net/beast.hpp"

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

    asio::io_context& ioc_;
    tcp::acceptor acceptor_;
    ServerContext& context_;
};

} // namespace clicker::net
