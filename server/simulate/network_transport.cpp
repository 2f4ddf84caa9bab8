#include "server/simulate/network_transport.hpp"

#include "server/session/scheduler.hpp"
#include "server/simulate/http_exchange.hpp"
#include "server/simulate/load_stats.hpp"

#include <chrono>

namespace clicker::simulate {

namespace http = net::http;

namespace {

// The server answers a participant request after one commit; a request this
// slow has failed as far as a participant is concerned.
constexpr std::chrono::seconds request_timeout{30};

// A server that restarts is back within a few seconds; a participant asks
// again about twice a second for up to 15 s before giving up.
constexpr int connect_attempts = 30;
constexpr std::chrono::milliseconds connect_retry_delay{500};

const nlohmann::json* member(const nlohmann::json& j, const char* key)
{
    if (!j.is_object()) {
        return nullptr;
    }
    const auto it = j.find(key);
    return it == j.end() ? nullptr : &*it;
}

} // namespace

NetworkTransport::NetworkTransport(net::asio::io_context& ioc, WsTarget server,
                                   std::shared_ptr<session::Scheduler> scheduler, LoadStats& stats)
    : ioc_(ioc), server_(std::move(server)), scheduler_(std::move(scheduler)), stats_(stats)
{
}

void NetworkTransport::call(http::verb method, const std::string& target, const std::string& body,
                            const std::string& cookie, std::function<void(ApiResponse)> done)
{
    send(method, target, body, cookie, 0, std::move(done));
}

void NetworkTransport::send(http::verb method, const std::string& target, const std::string& body,
                            const std::string& cookie, int attempt, std::function<void(ApiResponse)> done)
{
    // One connection per request (see HttpExchange), so no keep-alive.
    auto req = api_request(method, target, body, cookie, server_.host, false);
    const auto started = std::chrono::steady_clock::now();
    HttpExchange::run(
        ioc_, server_.endpoint, std::move(req), request_timeout,
        [this, started, method, target, body, cookie, attempt, done = std::move(done)](
            std::optional<http::response<http::string_body>> res, std::string error) mutable {
            if (!res) {
                stats_.add_failure("http " + error.substr(0, error.find(':')));
                // What a participant does with the page's "could not reach the
                // server, try again" while a server restarts. Asking again is
                // safe even if the first request reached the server: a
                // submission already stored answers "duplicate".
                if (attempt + 1 < connect_attempts) {
                    auto timer = std::make_shared<net::asio::steady_timer>(ioc_, connect_retry_delay);
                    timer->async_wait([this, timer, method, target, body, cookie, attempt,
                                       done = std::move(done)](net::error_code) mutable {
                        send(method, target, body, cookie, attempt + 1, std::move(done));
                    });
                    return;
                }
                // Status 0 and the reason as the body, so the participant's problem names it.
                return done(ApiResponse{0, {{"error", std::string(http::to_string(method)) + " " + target + ": " + error}}, {}});
            }
            stats_.add_request(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count());
            if (res->result_int() >= 400) {
                stats_.add_failure("http status " + std::to_string(res->result_int()));
            }
            done(api_response_of(*res));
        });
}

TrainingOpening NetworkTransport::open_training(const std::string& cookie, const nlohmann::json& phase)
{
    // The server's answers are parsed without trusting their shape (json::value throws on a wrong type).
    const nlohmann::json* params = member(phase, "params");
    const nlohmann::json* block = params ? member(*params, "block") : nullptr;
    if (!block || !block->is_object()) {
        return {{}, nullptr, "the flow's view of the training phase has no block", {}};
    }
    std::optional<double> fixed_ms;
    const nlohmann::json* speed = member(*block, "speed");
    const nlohmann::json* model = speed ? member(*speed, "model") : nullptr;
    const nlohmann::json* interval = speed ? member(*speed, "interval_ms") : nullptr;
    if (model && *model == "fixed" && interval && interval->is_number() && interval->get<double>() > 0) {
        fixed_ms = interval->get<double>();
    }
    auto link = [this, cookie, fixed_ms] {
        return std::make_shared<WsTrainingLink>(ioc_, server_, cookie, scheduler_, fixed_ms, stats_);
    };
    return {*block, link(), {}, [this, link] {
                stats_.add_ws_reconnect();
                return link();
            }};
}

} // namespace clicker::simulate
