#pragma once
// The far end of a training session: a WebSocket connection in clicker
// serve, a simulated trainer in clicker simulate and the tests. The session
// holds it while attached and drops it on detach.

#include <string>

namespace clicker::session {

class Peer {
public:
    virtual ~Peer() = default;
    // Queues one protocol message (text). May be called from the session's thread only.
    virtual void send(std::string text) = 0;
    // Ends the connection with a WebSocket close code and a reason for the page.
    virtual void close(int code, std::string reason) = 0;

protected:
    Peer() = default;
    Peer(const Peer&) = default;
    Peer& operator=(const Peer&) = default;
};

// Close codes of the training socket (docs/PROTOCOL.md).
namespace close_code {
inline constexpr int ended = 1000;           // the block ended; the page moves on
inline constexpr int no_training = 4001;     // no training-type phase is open for this participant
inline constexpr int cannot_run = 4002;      // the block cannot run (a server-side problem, logged)
inline constexpr int replaced = 4003;        // the same session was opened in another tab
inline constexpr int withdrawn = 4004;       // the participant withdrew; their data are deleted
} // namespace close_code

} // namespace clicker::session
