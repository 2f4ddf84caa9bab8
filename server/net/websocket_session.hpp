#pragma once
// One WebSocket connection: limits (message size, rate, timeouts), one read
// and one write in flight, a bounded outbound queue. Messages go to the
// connection's TrainingSession, which runs on the same strand.

#include "server/net/beast.hpp"
#include "server/net/outbox.hpp"
#include "server/http/request.hpp"

#include <chrono>
#include <deque>
#include <memory>
#include <optional>

namespace clicker::session {
class TrainingSession;
}

namespace clicker::net {

struct ServerContext;

class WebSocketSession : public Outbox, public std::enable_shared_from_this<WebSocketSession> {
public:
    WebSocketSession(tcp::socket&& socket, ServerContext& context);
    ~WebSocketSession() override;
    WebSocketSession(const WebSocketSession&) = delete;
    WebSocketSession& operator=(const WebSocketSession&) = delete;

    void run(web::Request request);
    void send(std::shared_ptr<const std::string> message) override;

private:
    void on_accept(error_code ec);
    void do_read();
    void on_read(error_code ec, std::size_t bytes);
    void do_write();
    void on_write(error_code ec, std::size_t bytes);
    bool take_rate_token();
    void close(websocket::close_code code, const char* why);
    void abort_connection();

    websocket::stream<beast::tcp_stream> ws_;
    beast::flat_buffer buffer_;
    ServerContext& context_;
    std::shared_ptr<session::TrainingSession> training_;
    std::deque<std::shared_ptr<const std::string>> outbound_;
    std::size_t outbound_bytes_ = 0;
    bool writing_ = false;
    bool closing_ = false;
    std::optional<websocket::close_reason> pending_close_;
    double tokens_;
    std::chrono::steady_clock::time_point last_refill_;
};

} // namespace clicker::net
