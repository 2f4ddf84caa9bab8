#include "server/simulate/in_process_transport.hpp"

#include "server/flow/training_gateway.hpp"
#include "server/http/cookies.hpp"
#include "server/net/server_context.hpp"
#include "server/session/peer.hpp"
#include "server/session/session_host.hpp"
#include "server/session/training_session.hpp"

namespace clicker::simulate {

namespace {

// The page attached to its session directly: what it sends is what the
// session would have read from a WebSocket. The session is found or made
// only when the page opens the link, as the endpoint does on upgrade.
class SessionLink final : public TrainingLink {
public:
    SessionLink(session::SessionHost& sessions, flow::TrainingAssignment assignment)
        : sessions_(sessions), assignment_(std::move(assignment))
    {
    }

    void open(std::shared_ptr<session::Peer> page) override
    {
        page_ = page.get();
        session_ = sessions_.open(assignment_, std::move(page));
    }

    void send(std::string text) override
    {
        if (session_) {
            session_->receive(page_, std::move(text));
        }
    }

private:
    session::SessionHost& sessions_;
    flow::TrainingAssignment assignment_;
    std::shared_ptr<session::TrainingSession> session_;
    const session::Peer* page_ = nullptr;
};

} // namespace

InProcessTransport::InProcessTransport(const InProcessApi& api, net::ServerContext& context)
    : api_(api), context_(context)
{
}

void InProcessTransport::call(boost::beast::http::verb method, const std::string& target, const std::string& body,
                              const std::string& cookie, std::function<void(ApiResponse)> done)
{
    api_.call(method, target, body, cookie, std::move(done));
}

TrainingOpening InProcessTransport::open_training(const std::string& cookie, const nlohmann::json& phase)
{
    auto& ctx = context_;
    // What the WebSocket endpoint does on upgrade (server/net/websocket_session.cpp).
    const std::string token = web::cookie_value(cookie, web::participant_cookie).value_or("");
    const auto assignment = ctx.training_gateway->current_training(token);
    if (!assignment) {
        return {{}, nullptr, "no training block is open for phase " + std::to_string(phase.value("index", -1)), {}};
    }
    return {assignment->block, std::make_shared<SessionLink>(*ctx.sessions, *assignment), {}, {}};
}

} // namespace clicker::simulate
