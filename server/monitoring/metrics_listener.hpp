#pragma once
// The /metrics endpoint on its own address (serve --metrics-listen), apart
// from the participants' listener: a monitoring system on a private address
// or loopback scrapes it; the public proxy never routes to it. Each
// connection answers one request and closes; limits: small headers, no body,
// a read timeout and a few connections at a time.

#include "server/net/beast.hpp"

#include <atomic>
#include <functional>
#include <memory>
#include <string>

namespace clicker::monitoring {

class MetricsListener : public std::enable_shared_from_this<MetricsListener> {
public:
    using Render = std::function<std::string()>;

    // Throws boost::system::system_error if the endpoint cannot be bound.
    MetricsListener(net::asio::io_context& ioc, const net::tcp::endpoint& endpoint, Render render);

    void run();
    [[nodiscard]] net::tcp::endpoint local_endpoint() const { return acceptor_.local_endpoint(); }

private:
    void do_accept();
    void on_accept(net::error_code ec, net::tcp::socket socket);

    net::asio::io_context& ioc_;
    net::tcp::acceptor acceptor_;
    Render render_;
    std::shared_ptr<std::atomic<int>> open_ = std::make_shared<std::atomic<int>>(0);
};

} // namespace clicker::monitoring
