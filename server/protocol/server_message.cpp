#include "server/protocol/server_message.hpp"

#include "server/protocol/client_message.hpp"

#include <nlohmann/json.hpp>

namespace clicker::protocol {

std::string encode(const std::string& type, nlohmann::json body)
{
    if (!body.is_object()) {
        body = nlohmann::json::object();
    }
    body["v"] = version;
    body["type"] = type;
    return body.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

std::string ack_message(std::int64_t seq) { return encode("ack", {{"seq", seq}}); }

std::string error_message(const std::string& reason) { return encode("error", {{"reason", reason}}); }

} // namespace clicker::protocol
