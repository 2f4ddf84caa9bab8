#pragma once
// A training block's connection over the network, as the trainer's page
// opens it (web/js/training/protocol.js): a WebSocket to /ws on the server's
// host:port with the participant's cookie on the upgrade. One strand per
// connection, one read and one write in flight, timeouts on connect,
// handshake and silence. The server's messages and the end of the
// connection are posted to the page's scheduler.

#include "server/net/beast.hpp"
#include "server/simulate/participant_transport.hpp"

#include <chrono>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace clicker::session {
class Scheduler;
}

namespace clicker::simulate {

class LoadStats;

struct WsTarget {
    net::tcp::endpoint endpoint;
    std::string host; // the Host header: "HOST:PORT" as given to --connect
};

class WsTrainingLink final : public TrainingLink, public std::enable_shared_from_this<WsTrainingLink> {
public:
    // `fixed_interval_ms`: the block's step interval if its speed is fixed,
    // for the step lateness the page observes (LoadStats::add_block_steps).
    // `stats` must outlive every connection.
    WsTrainingLink(net::asio::io_context& ioc, WsTarget target, std::string cookie,
                   std::shared_ptr<session::Scheduler> page_scheduler, std::optional<double> fixed_interval_ms,
                   LoadStats& stats);

    void open(std::shared_ptr<session::Peer> page) override;
    void send(std::string text) override;

private:
    void on_connect(net::error_code ec);
    void on_handshake(net::error_code ec);
    void do_read();
    void on_read(net::error_code ec, std::size_t);
    void do_write();
    void on_write(net::error_code ec, std::size_t);
    void note_step(const std::string& text);
    // Tells the page the connection is over (once) and lets it go.
    void finish(int code, std::string reason);

    net::websocket::stream<net::beast::tcp_stream> ws_;
    net::beast::flat_buffer buffer_;
    WsTarget target_;
    std::string cookie_;
    std::shared_ptr<session::Scheduler> page_scheduler_;
    std::optional<double> fixed_interval_ms_;
    LoadStats& stats_;
    std::shared_ptr<session::Peer> page_;
    std::deque<std::string> outbound_;
    bool open_ = false;
    bool writing_ = false;
    bool finished_ = false;
    std::vector<double> step_offsets_ms_;
};

} // namespace clicker::simulate
