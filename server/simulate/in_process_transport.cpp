#include "server/simulate/in_process_transport.hpp"

#include "server/flow/training_gateway.hpp"
#include "server/http/cookies.hpp"
#include "server/net/server_context.hpp"
#include "server/session/peer.hpp"
#include "server/session/training_session.hpp"

namespace clicker::simulate {

namespace {

// The page attached to its session directly: what it sends is what the
// session would have read from a WebSocket. The session is found or made
// only when the page opens the link, as the endpoint does on upgrade.
class SessionLink final : public TrainingLink {
public:
    SessionLink(net::ServerContext& context, flow::TrainingAssignment assignment,
                std::shared_ptr<session::Scheduler> scheduler)
        : context_(context), assignment_(std::move(assignment)), scheduler_(std::move(scheduler))
    {
    }

    void open(std::shared_ptr<session::Peer> page) override
    {
        auto& ctx = context_;
        session::SessionServices services{ctx.writer,           ctx.training_gateway,       &ctx.plans,
                                          &ctx.study.resources, &ctx.training_sessions, &ctx.step_lateness};
        services.ids = ctx.ids;
        bool created = false;
        session_ = ctx.training_sessions.find_or_create(session::TrainingSession::key_of(assignment_), [&] {
            created = true;
            ++ctx.counters.sessions_started;
            return std::make_shared<session::TrainingSession>(services, assignment_, scheduler_);
        });
        if (created) {
            session_->start();
        }
        page_ = page.get();
        session_->attach(std::move(page));
    }

    void send(std::string text) override
    {
        if (session_) {
            session_->receive(page_, std::move(text));
        }
    }

private:
    net::ServerContext& context_;
    flow::TrainingAssignment assignment_;
    std::shared_ptr<session::Scheduler> scheduler_;
    std::shared_ptr<session::TrainingSession> session_;
    const session::Peer* page_ = nullptr;
};

} // namespace

InProcessTransport::InProcessTransport(const InProcessApi& api, net::ServerContext& context,
                                       std::shared_ptr<session::Scheduler> scheduler)
    : api_(api), context_(context), scheduler_(std::move(scheduler))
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
    return {assignment->block, std::make_shared<SessionLink>(ctx, *assignment, scheduler_), {}, {}};
}

} // namespace clicker::simulate
