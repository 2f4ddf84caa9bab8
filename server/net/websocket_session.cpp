#include "server/net/websocket_session.hpp"

#include "server/net/limits.hpp"
#include "server/net/server_context.hpp"
#include "server/protocol/client_message.hpp"
#include "server/protocol/server_message.hpp"
#include "server/session/clock.hpp"
#include "server/session/training_session.hpp"

#include <spdlog/spdlog.h>

namespace clicker::net {

WebSocketSession::WebSocketSession(tcp::socket&& socket, ServerContext& context)
    : ws_(std::move(socket)), context_(context), tokens_(limits::ws_message_burst),
      last_refill_(std::chrono::steady_clock::now())
{
    ++context_.counters.open_connections;
}

WebSocketSession::~WebSocketSession()
{
    --context_.counters.open_connections;
    if (training_) {
        training_->stop();
    }
}

void WebSocketSession::run(web::Request request)
{
    // The HTTP read timer no longer applies; the WebSocket has its own
    // handshake and idle timeouts (with pings) from here on.
    beast::get_lowest_layer(ws_).expires_never();
    ws_.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
    ws_.read_message_max(limits::ws_message_bytes);
    ws_.set_option(websocket::stream_base::decorator(
        [](websocket::response_type& res) { res.set(http::field::server, "clicker"); }));
    ws_.async_accept(request, beast::bind_front_handler(&WebSocketSession::on_accept, shared_from_this()));
}

void WebSocketSession::on_accept(error_code ec)
{
    if (ec) {
        spdlog::debug("websocket accept: {}", ec.message());
        return;
    }
    ws_.text(true);
    training_ = std::make_shared<session::TrainingSession>(ws_.get_executor(), context_, weak_from_this(),
                                                           session::steady_clock_source());
    training_->start();
    do_read();
}

void WebSocketSession::do_read()
{
    ws_.async_read(buffer_, beast::bind_front_handler(&WebSocketSession::on_read, shared_from_this()));
}

void WebSocketSession::on_read(error_code ec, std::size_t)
{
    if (ec) {
        // Over read_message_max, Beast has already sent close 1009.
        if (ec != websocket::error::closed && ec != asio::error::operation_aborted &&
            ec != beast::error::timeout) {
            spdlog::debug("websocket read: {}", ec.message());
        }
        if (training_) {
            training_->stop();
        }
        return;
    }
    if (!take_rate_token()) {
        ++context_.counters.messages_rejected;
        return close(websocket::close_code::policy_error, "message rate limit exceeded");
    }
    const std::string text = beast::buffers_to_string(buffer_.data());
    buffer_.consume(buffer_.size());
    const auto received = training_->now_us();
    const protocol::ClientMessage message = protocol::parse_client_message(text);
    if (const auto* error = std::get_if<protocol::ParseError>(&message)) {
        // Bad input is answered, never fatal: the connection stays up.
        ++context_.counters.messages_rejected;
        send(std::make_shared<const std::string>(protocol::error_message(error->reason)));
    } else if (const auto* feedback = std::get_if<protocol::FeedbackMessage>(&message)) {
        training_->on_feedback(*feedback, received);
    }
    do_read();
}

bool WebSocketSession::take_rate_token()
{
    // A token bucket: a sustained rate with a burst allowance.
    const auto now = std::chrono::steady_clock::now();
    const double elapsed = std::chrono::duration<double>(now - last_refill_).count();
    last_refill_ = now;
    tokens_ = std::min(limits::ws_message_burst, tokens_ + elapsed * limits::ws_messages_per_second);
    if (tokens_ < 1.0) {
        return false;
    }
    tokens_ -= 1.0;
    return true;
}

void WebSocketSession::send(std::shared_ptr<const std::string> message)
{
    if (closing_) {
        return;
    }
    outbound_bytes_ += message->size();
    outbound_.push_back(std::move(message));
    if (outbound_.size() > limits::ws_outbound_messages || outbound_bytes_ > limits::ws_outbound_bytes) {
        // The client has stopped reading: a close frame would queue behind
        // the backlog, so drop the TCP connection instead.
        spdlog::info("closing a websocket whose client stopped reading ({} messages queued)", outbound_.size());
        return abort_connection();
    }
    if (!writing_) {
        do_write();
    }
}

void WebSocketSession::do_write()
{
    writing_ = true;
    ws_.async_write(asio::buffer(*outbound_.front()),
                    beast::bind_front_handler(&WebSocketSession::on_write, shared_from_this()));
}

void WebSocketSession::on_write(error_code ec, std::size_t)
{
    writing_ = false;
    if (ec) {
        outbound_.clear();
        outbound_bytes_ = 0;
        return;
    }
    outbound_bytes_ -= outbound_.front()->size();
    outbound_.pop_front();
    if (pending_close_) {
        ws_.async_close(*pending_close_, [self = shared_from_this()](error_code) {});
        return;
    }
    if (!outbound_.empty() && !closing_) {
        do_write();
    }
}

void WebSocketSession::close(websocket::close_code code, const char* why)
{
    if (closing_) {
        return;
    }
    closing_ = true;
    if (training_) {
        training_->stop();
    }
    if (writing_) {
        // A close may not start while a write is in flight: send it after.
        pending_close_ = websocket::close_reason(code, why);
        return;
    }
    ws_.async_close(websocket::close_reason(code, why), [self = shared_from_this()](error_code) {});
}

void WebSocketSession::abort_connection()
{
    closing_ = true;
    if (training_) {
        training_->stop();
    }
    error_code ec;
    beast::get_lowest_layer(ws_).socket().shutdown(tcp::socket::shutdown_both, ec);
    beast::get_lowest_layer(ws_).socket().close(ec);
}

} // namespace clicker::net
