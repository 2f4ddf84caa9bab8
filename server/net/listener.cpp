#include "server/net/listener.hpp"

#include "server/net/http_session.hpp"
#include "server/net/limits.hpp"
#include "server/net/server_context.hpp"

#include <spdlog/spdlog.h>

namespace clicker::net {

Listener::Listener(asio::io_context& ioc, const tcp::endpoint& endpoint, ServerContext& context)
    : ioc_(ioc), acceptor_(asio::make_strand(ioc)), backoff_(acceptor_.get_executor()), context_(context)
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
    if (ec == asio::error::operation_aborted) {
        return; // shutting down
    }
    if (ec) {
        // Out of descriptors, the connection stays in the kernel's queue and
        // accept() fails again at once: free some held by idle connections
        // and retry after a pause instead of spinning (and logging) in a loop.
        const bool out_of_descriptors = ec == asio::error::no_descriptors || ec.value() == ENFILE ||
                                        ec == asio::error::no_buffer_space || ec == asio::error::no_memory;
        const std::size_t evicted = out_of_descriptors ? context_.connections.evict_idle(limits::accept_evict_batch) : 0;
        accept_errors_.log(spdlog::level::warn,
                           fmt::format("accept: {}; {} open connections, {} idle ones closed, retrying in {} ms",
                                       ec.message(), context_.connections.open(), evicted,
                                       limits::accept_backoff.count()));
        backoff_.expires_after(limits::accept_backoff);
        backoff_.async_wait([self = shared_from_this()](error_code wait_ec) {
            if (!wait_ec) {
                self->do_accept();
            }
        });
        return;
    }
    admit(std::move(socket));
    do_accept();
}

void Listener::admit(tcp::socket socket)
{
    error_code ec;
    const auto peer = socket.remote_endpoint(ec);
    if (ec) {
        return; // already gone
    }
    Admission admission = context_.connections.admit(peer.address());
    if (!admission.slot) {
        const auto& policy = context_.connections.policy();
        refusals_.log(spdlog::level::warn,
                      admission.refusal == Refusal::address_full
                          ? fmt::format("refusing a connection from {}: it holds {} already (--connections-per-address)",
                                        normalised(peer.address()).to_string(), policy.per_address)
                          : fmt::format("refusing a connection: {} open, none idle (--max-connections)",
                                        policy.max_connections));
        socket.close(ec);
        return;
    }
    if (admission.evicted) {
        refusals_.log(spdlog::level::info,
                      fmt::format("{} connections open (the cap): closed the longest-idle one for a new client",
                                  context_.connections.policy().max_connections));
    }
    // Small messages (a ping and a step, an answer on a kept-alive
    // connection) must not wait for the peer's delayed ACK (Nagle: ~40 ms).
    socket.set_option(tcp::no_delay(true), ec);
    std::make_shared<HttpSession>(std::move(socket), context_, std::move(*admission.slot))->run();
}

} // namespace clicker::net
