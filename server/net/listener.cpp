#include "server/net/listener.hpp"

#include "server/net/http_session.hpp"
#include "server/net/limits.hpp"
#include "server/net/server_context.hpp"

#include <spdlog/spdlog.h>

namespace clicker::net {

Listener::Listener(asio::io_context& ioc, const tcp::endpoint& endpoint, ServerContext& context)
    : ioc_(ioc), acceptor_(asio::make_strand(ioc)), context_(context)
{
    acceptor_.open(endpoint.protocol());
    acceptor_.set_option(asio::socket_base::reuse_address(true));
    acceptor_.bind(endpoint);
    acceptor_.listen(asio::socket_base::max_listen_connections);
}

void Listener::run() { do_accept(); }

void Listener::do_accept()
{
    // The new connection gets its own strand: all of its handlers, and its
    // training session's timers, run serialised on it.
    acceptor_.async_accept(asio::make_strand(ioc_),
                           beast::bind_front_handler(&Listener::on_accept, shared_from_this()));
}

void Listener::on_accept(error_code ec, tcp::socket socket)
{
    if (ec) {
        if (ec == asio::error::operation_aborted) {
            return; // shutting down
        }
        spdlog::warn("accept: {}", ec.message());
    } else if (context_.counters.open_connections.load() >= static_cast<std::int64_t>(limits::max_connections)) {
        spdlog::warn("refusing a connection: {} already open", limits::max_connections);
    } else {
        std::make_shared<HttpSession>(std::move(socket), context_)->run();
    }
    do_accept();
}

} // namespace clicker::net
