#pragma once
// One WebSocket connection: limits (message size, the participant's rates,
// timeouts), one read
// and one write in flight, a bounded outbound queue. The upgrade names the
// participant by the `clicker_participant` cookie; the study engine says
// which training block is theirs, and the connection attaches to that
// block's TrainingSession (an existing one when it reconnects), which runs
// on its own strand.

#include "server/flow/training_gateway.hpp"
#include "server/net/beast.hpp"
#include "server/net/connection_table.hpp"
#include "server/net/outbox.hpp"
#include "server/http/request.hpp"

#include <chrono>
#include <deque>
#include <memory>
#include <optional>
#include <string>

namespace clicker::session {
class TrainingSession;
class Peer;
} // namespace clicker::session

namespace clicker::net {

struct ServerContext;
class ParticipantRate;

class WebSocketSession : public Outbox, public std::enable_shared_from_this<WebSocketSession> {
public:
    WebSocketSession(tcp::socket&& socket, ServerContext& context, ConnectionSlot slot);
    ~WebSocketSession() override;
    WebSocketSession(const WebSocketSession&) = delete;
    WebSocketSession& operator=(const WebSocketSession&) = delete;

    void run(web::Request request);
    // Both must be called on this connection's strand.
    void send(std::shared_ptr<const std::string> message) override;
    void close(websocket::close_code code, std::string why);

private:
    void on_accept(error_code ec);
    void on_assignment(std::optional<flow::TrainingAssignment> assignment);
    void do_read();
    void on_read(error_code ec, std::size_t bytes);
    void do_write();
    void on_write(error_code ec, std::size_t bytes);
    void abort_connection();
    void detach();

    websocket::stream<beast::tcp_stream> ws_;
    beast::flat_buffer buffer_;
    ServerContext& context_;
    ConnectionSlot slot_;
    std::string token_;
    // The participant's message rate, shared with their other connections.
    std::shared_ptr<ParticipantRate> rate_;
    std::shared_ptr<session::TrainingSession> training_;
    std::shared_ptr<session::Peer> peer_;
    std::deque<std::shared_ptr<const std::string>> outbound_;
    std::size_t outbound_bytes_ = 0;
    bool writing_ = false;
    bool closing_ = false;
    std::optional<websocket::close_reason> pending_close_;
};

} // namespace clicker::net
