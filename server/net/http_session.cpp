#include "server/net/http_session.hpp"

#include "server/http/origin.hpp"
#include "server/http/client_address.hpp"
#include "server/http/router.hpp"
#include "server/net/limits.hpp"
#include "server/net/server_context.hpp"
#include "server/net/websocket_session.hpp"

#include <spdlog/spdlog.h>

namespace clicker::net {

HttpSession::HttpSession(tcp::socket&& socket, ServerContext& context, ConnectionSlot slot)
    : stream_(std::move(socket)), context_(context), slot_(std::move(slot))
{
}

void HttpSession::run()
{
    // Start on the connection's strand, so the session never races itself.
    asio::dispatch(stream_.get_executor(), beast::bind_front_handler(&HttpSession::do_read, shared_from_this()));
}

void HttpSession::evict()
{
    asio::dispatch(stream_.get_executor(), [self = shared_from_this()] {
        error_code ec;
        self->stream_.socket().shutdown(tcp::socket::shutdown_both, ec);
        self->stream_.close();
    });
}

void HttpSession::do_read()
{
    parser_.emplace();
    parser_->header_limit(limits::http_header_bytes);
    parser_->body_limit(limits::http_body_bytes);
    // The header has its own deadline, shorter than the body's: a client
    // that trickles a header (slowloris) holds a descriptor for 10 s at
    // most, and meanwhile may be closed for a newcomer.
    stream_.expires_after(limits::http_header_timeout);
    slot_.idle(weak_from_this());
    http::async_read_header(stream_, buffer_, *parser_,
                            beast::bind_front_handler(&HttpSession::on_header, shared_from_this()));
}

void HttpSession::on_header(error_code ec, std::size_t bytes)
{
    slot_.busy();
    if (ec || parser_->is_done()) {
        return on_read(ec, bytes);
    }
    stream_.expires_after(limits::http_body_timeout);
    http::async_read(stream_, buffer_, *parser_, beast::bind_front_handler(&HttpSession::on_read, shared_from_this()));
}

void HttpSession::on_read(error_code ec, std::size_t)
{
    if (ec == http::error::end_of_stream) {
        return do_close();
    }
    if (ec == http::error::body_limit || ec == http::error::header_limit) {
        return refuse_too_large(ec);
    }
    if (ec) {
        if (ec != beast::error::timeout && ec != asio::error::operation_aborted) {
            spdlog::debug("http read: {}", ec.message());
        }
        return;
    }
    handle();
}

void HttpSession::refuse_too_large(error_code ec)
{
    // Tell the client why before closing; it will not be read further.
    auto res = std::make_shared<http::response<http::string_body>>(
        ec == http::error::body_limit ? http::status::payload_too_large : http::status::request_header_fields_too_large,
        11);
    res->set(http::field::content_type, "text/plain; charset=utf-8");
    res->body() = ec.message() + "\n";
    res->keep_alive(false);
    res->prepare_payload();
    http::async_write(stream_, *res, [self = shared_from_this(), res](error_code, std::size_t) { self->do_close(); });
}

void HttpSession::handle()
{
    auto request = parser_->release();
    if (websocket::is_upgrade(request) && web::is_websocket_endpoint(request.target())) {
        // A page of another site must not open a participant's session with
        // the participant's cookie (cross-site WebSocket hijacking).
        if (!web::same_origin(request)) {
            ++context_.counters.messages_rejected;
            auto res = std::make_shared<http::response<http::string_body>>(http::status::forbidden, request.version());
            res->set(http::field::content_type, "text/plain; charset=utf-8");
            res->body() = "cross-site WebSocket refused\n";
            res->keep_alive(false);
            res->prepare_payload();
            http::async_write(stream_, *res, [self = shared_from_this(), res](error_code, std::size_t) { self->do_close(); });
            return;
        }
        // The WebSocketSession takes the connection's slot; this object is done.
        std::make_shared<WebSocketSession>(stream_.release_socket(), context_, std::move(slot_))->run(std::move(request));
        return;
    }
    const bool keep_alive = request.keep_alive();
    // Who the request comes from, for the per-address limits (new
    // participants, sign-ins): the peer, or behind a trusted proxy the client
    // it names (http/client_address.hpp); set here so a client can never
    // supply it.
    error_code address_ec;
    const auto peer = asio::ip::make_address(slot_.address(), address_ec);
    request.set("X-Clicker-Peer",
                address_ec ? slot_.address()
                           : web::client_address(peer, request["X-Forwarded-For"],
                                                 context_.connections.policy().trusted_proxies));
    // The handler may answer from another thread (after a commit): hop back
    // to this connection's strand to write.
    auto self = shared_from_this();
    context_.counters.http_requests.fetch_add(1, std::memory_order_relaxed); // GET /metrics
    web::handle_request(context_.routes, std::move(request), [self, keep_alive](http::message_generator response) {
        auto message = std::make_shared<http::message_generator>(std::move(response));
        asio::dispatch(self->stream_.get_executor(), [self, keep_alive, message] {
            beast::async_write(self->stream_, std::move(*message),
                               beast::bind_front_handler(&HttpSession::on_write, self, keep_alive));
        });
    });
}

void HttpSession::on_write(bool keep_alive, error_code ec, std::size_t)
{
    if (ec) {
        return;
    }
    if (!keep_alive) {
        return do_close();
    }
    do_read();
}

void HttpSession::do_close()
{
    error_code ec;
    stream_.socket().shutdown(tcp::socket::shutdown_send, ec);
}

} // namespace clicker::net
