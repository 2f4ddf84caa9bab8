#pragma once
// The virtual-time transport: API requests go to the registered route
// handlers (InProcessApi) and a training block's page attaches to its
// TrainingSession through the server's session::SessionHost, exactly as the
// WebSocket endpoint does (server/net/websocket_session.cpp); the host's
// sessions run on the simulation's scheduler.

#include "server/simulate/in_process_api.hpp"
#include "server/simulate/participant_transport.hpp"

#include <memory>

namespace clicker::net {
struct ServerContext;
}
namespace clicker::simulate {

class InProcessTransport final : public ParticipantTransport {
public:
    // `api` and `context` must outlive this object.
    InProcessTransport(const InProcessApi& api, net::ServerContext& context);

    void call(boost::beast::http::verb method, const std::string& target, const std::string& body,
              const std::string& cookie, std::function<void(ApiResponse)> done) override;
    [[nodiscard]] TrainingOpening open_training(const std::string& cookie, const nlohmann::json& phase) override;

private:
    const InProcessApi& api_;
    net::ServerContext& context_;
};

} // namespace clicker::simulate
