#pragma once
// How a simulated participant reaches the server, so SimulatedParticipant and
// SimulatedPage do not know which mode they run in: in process on virtual
// time (InProcessTransport: the route handlers and the session registry
// themselves) or over the network in real time (NetworkTransport: HTTP and
// the /ws WebSocket, as a browser).

#include "server/simulate/api_response.hpp"

#include <boost/beast/http/verb.hpp>

#include <nlohmann/json.hpp>

#include <functional>
#include <memory>
#include <string>

namespace clicker::session {
class Peer;
}

namespace clicker::simulate {

// The page's end of one training block's connection.
class TrainingLink {
public:
    virtual ~TrainingLink() = default;
    // Connects `page`: from now on the server's messages reach page->send()
    // and the end of the connection page->close(), on the page's scheduler.
    virtual void open(std::shared_ptr<session::Peer> page) = 0;
    // One protocol message (JSON text) from the page; called on the page's scheduler.
    virtual void send(std::string text) = 0;

protected:
    TrainingLink() = default;
    TrainingLink(const TrainingLink&) = default;
    TrainingLink& operator=(const TrainingLink&) = default;
};

struct TrainingOpening {
    nlohmann::json block;                // the resolved block, for the simulated human's judge
    std::shared_ptr<TrainingLink> link;  // null if the block cannot be opened; `problem` says why
    std::string problem;
    // A new link to the same session, for the page to reconnect after a
    // dropped connection; empty where connections do not drop (in process).
    std::function<std::shared_ptr<TrainingLink>()> reconnect;
};

class ParticipantTransport {
public:
    virtual ~ParticipantTransport() = default;
    // One participant API request with the participant's cookie ("name=value",
    // may be empty). `done` runs once, on any thread; a failed connection
    // answers status 0 with a discarded body.
    virtual void call(boost::beast::http::verb method, const std::string& target, const std::string& body,
                      const std::string& cookie, std::function<void(ApiResponse)> done) = 0;
    // The training block open for the participant (`phase` is the flow's view
    // of it) and a link to its session; called on the participant's scheduler.
    [[nodiscard]] virtual TrainingOpening open_training(const std::string& cookie, const nlohmann::json& phase) = 0;

protected:
    ParticipantTransport() = default;
    ParticipantTransport(const ParticipantTransport&) = default;
    ParticipantTransport& operator=(const ParticipantTransport&) = default;
};

} // namespace clicker::simulate
