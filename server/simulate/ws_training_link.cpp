#include "server/simulate/ws_training_link.hpp"

#include "server/net/limits.hpp"
#include "server/session/peer.hpp"
#include "server/session/scheduler.hpp"
#include "server/simulate/load_stats.hpp"

#include <nlohmann/json.hpp>

namespace clicker::simulate {

namespace websocket = net::websocket;

namespace {

constexpr std::chrono::seconds connect_timeout{10};
constexpr std::chrono::seconds handshake_timeout{10};
// The server sends a step at least every few seconds and a ping every 2 s
// while a block runs; this much silence means it is gone.
constexpr std::chrono::seconds silence_timeout{30};
// What a page may have queued unsent before the connection is given up: a
// page sends a handful of messages per step, so more means the socket is stuck.
constexpr std::size_t outbound_limit = 256;
// WebSocket close 1006: the connection ended without a close frame.
constexpr int abnormal_close = 1006;

} // namespace

WsTrainingLink::WsTrainingLink(net::asio::io_context& ioc, WsTarget target, std::string cookie,
                               std::shared_ptr<session::Scheduler> page_scheduler,
                               std::optional<double> fixed_interval_ms, LoadStats& stats)
    : ws_(net::asio::make_strand(ioc)), target_(std::move(target)), cookie_(std::move(cookie)),
      page_scheduler_(std::move(page_scheduler)), fixed_interval_ms_(fixed_interval_ms), stats_(stats)
{
}

void WsTrainingLink::open(std::shared_ptr<session::Peer> page)
{
    net::asio::dispatch(ws_.get_executor(), [self = shared_from_this(), page = std::move(page)]() mutable {
        self->page_ = std::move(page);
        auto& tcp = net::beast::get_lowest_layer(self->ws_);
        tcp.expires_after(connect_timeout);
        tcp.async_connect(self->target_.endpoint,
                          net::beast::bind_front_handler(&WsTrainingLink::on_connect, self));
    });
}

void WsTrainingLink::on_connect(net::error_code ec)
{
    if (ec) {
        stats_.add_failure("websocket connect");
        return finish(abnormal_close, "connect: " + ec.message());
    }
    // As a browser does: small frames (a pong, a render ack) go out at once,
    // not after the server's delayed ACK (Nagle).
    net::error_code ignored;
    net::beast::get_lowest_layer(ws_).socket().set_option(net::tcp::no_delay(true), ignored);
    // From here the WebSocket's own timeouts apply, not the TCP stream's.
    net::beast::get_lowest_layer(ws_).expires_never();
    websocket::stream_base::timeout timeouts{};
    timeouts.handshake_timeout = handshake_timeout;
    timeouts.idle_timeout = silence_timeout;
    timeouts.keep_alive_pings = false;
    ws_.set_option(timeouts);
    // Larger server messages are not the protocol (a welcome is a few KiB).
    ws_.read_message_max(net::limits::ws_outbound_bytes);
    ws_.set_option(websocket::stream_base::decorator([cookie = cookie_](websocket::request_type& req) {
        req.set(net::http::field::user_agent, "clicker-simulate");
        if (!cookie.empty()) {
            req.set(net::http::field::cookie, cookie);
        }
    }));
    ws_.async_handshake(target_.host, "/ws",
                        net::beast::bind_front_handler(&WsTrainingLink::on_handshake, shared_from_this()));
}

void WsTrainingLink::on_handshake(net::error_code ec)
{
    if (ec) {
        stats_.add_failure("websocket handshake");
        return finish(abnormal_close, "handshake: " + ec.message());
    }
    stats_.add_ws_connection();
    ws_.text(true);
    open_ = true;
    do_read();
    if (!outbound_.empty() && !writing_) {
        do_write();
    }
}

void WsTrainingLink::do_read()
{
    ws_.async_read(buffer_, net::beast::bind_front_handler(&WsTrainingLink::on_read, shared_from_this()));
}

void WsTrainingLink::on_read(net::error_code ec, std::size_t)
{
    if (ec == websocket::error::closed) {
        // The server's close frame (Beast has answered it): its code is the protocol's verdict.
        const auto& why = ws_.reason();
        const int code = static_cast<int>(why.code);
        if (code != session::close_code::ended) {
            stats_.add_failure("websocket close " + std::to_string(code));
        }
        return finish(code, std::string(why.reason.c_str()));
    }
    if (ec) {
        stats_.add_failure(ec == net::beast::error::timeout ? "websocket silent too long" : "websocket read");
        return finish(abnormal_close, "read: " + ec.message());
    }
    stats_.add_ws_received();
    std::string text = net::beast::buffers_to_string(buffer_.data());
    buffer_.consume(buffer_.size());
    if (fixed_interval_ms_) {
        note_step(text);
    }
    page_scheduler_->post([page = page_, text = std::move(text)]() mutable { page->send(std::move(text)); });
    do_read();
}

void WsTrainingLink::note_step(const std::string& text)
{
    const auto m = nlohmann::json::parse(text, nullptr, false);
    if (!m.is_object() || !m.contains("type") || m["type"] != "step" || !m.contains("index") ||
        !m["index"].is_number_integer() || m["index"].get<std::int64_t>() < 0) {
        return;
    }
    const auto index = m["index"].get<std::int64_t>();
    // Step k is due k intervals after step 0 (absolute deadlines), so its
    // arrival minus k * T is the same for every step that is on time.
    const double now_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now().time_since_epoch()).count();
    step_offsets_ms_.push_back(now_ms - static_cast<double>(index) * *fixed_interval_ms_);
}

void WsTrainingLink::send(std::string text)
{
    net::asio::post(ws_.get_executor(), [self = shared_from_this(), text = std::move(text)]() mutable {
        if (self->finished_) {
            return;
        }
        if (self->outbound_.size() >= outbound_limit) {
            self->stats_.add_failure("websocket send queue full");
            net::error_code ignored;
            net::beast::get_lowest_layer(self->ws_).socket().close(ignored);
            return;
        }
        self->outbound_.push_back(std::move(text));
        if (self->open_ && !self->writing_) {
            self->do_write();
        }
    });
}

void WsTrainingLink::do_write()
{
    writing_ = true;
    ws_.async_write(net::asio::buffer(outbound_.front()),
                    net::beast::bind_front_handler(&WsTrainingLink::on_write, shared_from_this()));
}

void WsTrainingLink::on_write(net::error_code ec, std::size_t)
{
    writing_ = false;
    if (ec) {
        // The read side sees the same end of the connection and reports it.
        outbound_.clear();
        return;
    }
    stats_.add_ws_sent();
    outbound_.pop_front();
    if (!outbound_.empty() && !finished_) {
        do_write();
    }
}

void WsTrainingLink::finish(int code, std::string reason)
{
    if (finished_) {
        return;
    }
    finished_ = true;
    open_ = false;
    outbound_.clear();
    stats_.add_block_steps(step_offsets_ms_);
    step_offsets_ms_.clear();
    if (auto page = std::move(page_)) {
        page_scheduler_->post([page, code, reason = std::move(reason)]() mutable { page->close(code, std::move(reason)); });
    }
}

} // namespace clicker::simulate
