#pragma once
// clicker admin talking to a running clicker serve: it signs in as a
// researcher (as the dashboard does) and sends one state-changing request
// with the session's CSRF token, so a withdrawal while serving goes through
// the server, which ends the live session and deletes in order with its
// own writes. Plain HTTP to the server's own listen address (127.0.0.1:8080
// behind Caddy); the CLI never goes through the public HTTPS name.

#include <nlohmann/json.hpp>

#include <optional>
#include <string>

namespace clicker::app {

struct ServerAddress {
    std::string host;
    std::string port;
    std::string prefix; // "" or "/study-a" (serve --path-prefix)
};

// "http://127.0.0.1:8080[/prefix]"; nullopt for anything else.
[[nodiscard]] std::optional<ServerAddress> parse_server_url(const std::string& url);
// The address in a database lock's holder line ("pid 12, clicker serve --listen 127.0.0.1:8080").
[[nodiscard]] std::optional<ServerAddress> server_of_lock_holder(const std::string& holder);

struct CallResult {
    int status = 0;       // 0: no answer (see error)
    nlohmann::json body;  // the answer's JSON (null if it had none)
    std::string error;    // why there was no answer
};

// Signs in as `researcher` and POSTs `body` to `path` (under the prefix).
[[nodiscard]] CallResult call_as_researcher(const ServerAddress& server, const std::string& researcher,
                                            const std::string& password, const std::string& path,
                                            const nlohmann::json& body);

} // namespace clicker::app
