#include "server/net/websocket_session.hpp"

#include "server/flow/training_gateway.hpp"
#include "server/http/cookies.hpp"
#include "server/net/limits.hpp"
#include "server/net/participant_rates.hpp"
#include "server/net/server_context.hpp"
#include "server/protocol/server_message.hpp"
#include "server/session/peer.hpp"
#include "server/session/session_host.hpp"
#include "server/session/training_session.hpp"

#include <spdlog/spdlog.h>

namespace clicker::net {

namespace {

// The session's side of this connection: hops onto the connection's strand.
class WsPeer final : public session::Peer {
public:
    WsPeer(std::weak_ptr<WebSocketSession> ws, asio::any_io_executor executor)
        : ws_(std::move(ws)), executor_(std::move(executor))
    {
    }

    void send(std::string text) override
    {
        asio::post(executor_, [ws = ws_, text = std::make_shared<const std::string>(std::move(text))] {
            if (auto s = ws.lock()) {
                s->send(text);
            }
        });
    }

    void close(int code, std::string reason) override
    {
        asio::post(executor_, [ws = ws_, code, reason = std::move(reason)] {
            if (auto s = ws.lock()) {
                s->close(static_cast<websocket::close_code>(code), reason);
            }
        });
    }

private:
    std::weak_ptr<WebSocketSession> ws_;
    asio::any_io_executor executor_;
};

} // namespace

WebSocketSession::WebSocketSession(tcp::socket&& socket, ServerContext& context, ConnectionSlot slot)
    : ws_(std::move(socket)), context_(context), slot_(std::move(slot))
{
    slot_.busy();
}

WebSocketSession::~WebSocketSession() { detach(); }

void WebSocketSession::run(web::Request request)
{
    if (const auto cookie = request.find(http::field::cookie); cookie != request.end()) {
        token_ = web::cookie_value(cookie->value(), web::participant_cookie).value_or("");
    }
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
    if (!context_.training_gateway || token_.empty()) {
        return on_assignment(std::nullopt);
    }
    // A language block's prior may be answered from another thread: back on
    // this connection's strand with it (in place when already there).
    context_.training_gateway->current_training_then(
        token_, [self = shared_from_this()](std::optional<flow::TrainingAssignment> assignment) {
            asio::dispatch(self->ws_.get_executor(), [self, assignment = std::move(assignment)]() mutable {
                self->on_assignment(std::move(assignment));
            });
        });
}

void WebSocketSession::on_assignment(std::optional<flow::TrainingAssignment> assignment)
{
    // The refusal is a close with a reason the page can show, not a failed
    // handshake, so the page knows not to retry.
    if (!assignment) {
        ++context_.counters.messages_rejected;
        close(static_cast<websocket::close_code>(session::close_code::no_training),
              token_.empty() ? "no participant: open the study link first"
                             : "no training block is open for you now; reload the study page");
        return;
    }
    // The rates belong to the participant, not to this connection, and a
    // reconnect faster than the page's back-off is refused with 1013 (try
    // again later), which the page answers by backing off further.
    rate_ = context_.participant_rates.attach(assignment->participant_id, std::chrono::steady_clock::now());
    if (!rate_) {
        ++context_.counters.messages_rejected;
        close(websocket::close_code::try_again_later, "reconnecting too fast; wait a moment");
        return;
    }
    peer_ = std::make_shared<WsPeer>(weak_from_this(), ws_.get_executor());
    training_ = context_.sessions->open(*assignment, peer_);
    do_read();
}

void WebSocketSession::detach()
{
    if (training_ && peer_) {
        training_->detach(peer_.get());
    }
    training_.reset();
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
        detach();
        return;
    }
    if (!rate_ || !rate_->take_message(std::chrono::steady_clock::now())) {
        ++context_.counters.messages_rejected;
        return close(websocket::close_code::policy_error, "message rate limit exceeded");
    }
    std::string text = beast::buffers_to_string(buffer_.data());
    buffer_.consume(buffer_.size());
    if (training_) {
        training_->receive(peer_.get(), std::move(text));
    }
    do_read();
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
    if (!outbound_.empty()) {
        return do_write();
    }
    if (pending_close_) {
        ws_.async_close(*pending_close_, [self = shared_from_this()](error_code) {});
        pending_close_.reset();
    }
}

void WebSocketSession::close(websocket::close_code code, std::string why)
{
    if (closing_) {
        return;
    }
    closing_ = true;
    detach();
    if (writing_ || !outbound_.empty()) {
        // A close may not start while a write is in flight: send it after
        // what is queued (e.g. the "ended" message before close 1000).
        pending_close_ = websocket::close_reason(code, why);
        return;
    }
    ws_.async_close(websocket::close_reason(code, why), [self = shared_from_this()](error_code) {});
}

void WebSocketSession::abort_connection()
{
    closing_ = true;
    detach();
    error_code ec;
    beast::get_lowest_layer(ws_).socket().shutdown(tcp::socket::shutdown_both, ec);
    beast::get_lowest_layer(ws_).socket().close(ec);
}

} // namespace clicker::net
