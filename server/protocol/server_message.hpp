#pragma once
// Messages to the page. Every message carries {"v": protocol version, "type": ...}.

#include <cstdint>
#include <string>

#include <nlohmann/json_fwd.hpp>

namespace clicker::protocol {

// Serialises a message object, adding "v"; never throws on odd strings
// (invalid UTF-8 is replaced rather than aborting the session).
[[nodiscard]] std::string encode(const std::string& type, nlohmann::json body);

[[nodiscard]] std::string ack_message(std::int64_t seq);
[[nodiscard]] std::string error_message(const std::string& reason);

} // namespace clicker::protocol
