#pragma once
// What a session logic object may do with its connection: queue a message.
// The WebSocketSession implements it; sessions hold it weakly, so a closed
// connection simply stops receiving.

#include <memory>
#include <string>

namespace clicker::net {

class Outbox {
public:
    virtual ~Outbox() = default;
    // Must be called on the connection's strand.
    virtual void send(std::shared_ptr<const std::string> message) = 0;

protected:
    Outbox() = default;
    Outbox(const Outbox&) = default;
    Outbox& operator=(const Outbox&) = default;
};

} // namespace clicker::net
