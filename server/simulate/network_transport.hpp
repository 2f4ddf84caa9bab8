#pragma once
// The real-time transport of one simulated participant: the participant API
// over HTTP (HttpExchange, a request per connection) and each training block
// over a WebSocket (WsTrainingLink), against a running `clicker serve`, as a
// browser talks to it. Answers are posted to the participant's scheduler.

#include "server/net/beast.hpp"
#include "server/simulate/participant_transport.hpp"
#include "server/simulate/ws_training_link.hpp"

#include <memory>

namespace clicker::session {
class Scheduler;
}

namespace clicker::simulate {

class LoadStats;

class NetworkTransport final : public ParticipantTransport {
public:
    // `ioc` and `stats` must outlive this object and its connections.
    NetworkTransport(net::asio::io_context& ioc, WsTarget server, std::shared_ptr<session::Scheduler> scheduler,
                     LoadStats& stats);

    void call(boost::beast::http::verb method, const std::string& target, const std::string& body,
              const std::string& cookie, std::function<void(ApiResponse)> done) override;
    // The block comes from the flow's view of the phase (its `params.block`),
    // which is what the page is given; the server decides which session it is.
    [[nodiscard]] TrainingOpening open_training(const std::string& cookie, const nlohmann::json& phase) override;

private:
    void send(boost::beast::http::verb method, const std::string& target, const std::string& body,
              const std::string& cookie, int attempt, std::function<void(ApiResponse)> done);

    net::asio::io_context& ioc_;
    WsTarget server_;
    std::shared_ptr<session::Scheduler> scheduler_;
    LoadStats& stats_;
};

} // namespace clicker::simulate
