#pragma once
// Every limit on what comes from outside, in one place (docs/ARCHITECTURE.md
// explains each).

#include "server/protocol/input_rate.hpp"

#include <chrono>
#include <cstddef>

namespace clicker::net::limits {

inline constexpr std::size_t http_header_bytes = 8 * 1024;           // Beast's default
inline constexpr std::size_t http_body_bytes = 64 * 1024;            // our API bodies are small
inline constexpr std::chrono::seconds http_read_timeout{30};          // slow clients are closed
inline constexpr std::size_t ws_message_bytes = 4 * 1024;            // larger: close 1009
inline constexpr std::size_t ws_outbound_messages = 256;             // a client that stops reading is closed
inline constexpr std::size_t ws_outbound_bytes = 1024 * 1024;
inline constexpr double ws_messages_per_second = protocol::inputs_per_second; // sustained client rate
inline constexpr double ws_message_burst = protocol::input_burst;             // above it: close 1008
inline constexpr std::size_t max_connections = 4096;

} // namespace clicker::net::limits
