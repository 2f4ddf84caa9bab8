#pragma once
// Every limit on what comes from outside, in one place (docs/SECURITY.md
// explains each and why it has its value).

#include "server/protocol/input_rate.hpp"

#include <chrono>
#include <cstddef>

namespace clicker::net::limits {

// HTTP requests.
inline constexpr std::size_t http_header_bytes = 8 * 1024;           // Beast's default
inline constexpr std::size_t http_body_bytes = 64 * 1024;            // our API bodies are small
// A request's header must be complete this long after the connection (or
// the previous answer) is ready for it; a slow sender (slowloris) is closed.
inline constexpr std::chrono::seconds http_header_timeout{10};
// The body then has its own deadline: a slow upload is not a slow header.
inline constexpr std::chrono::seconds http_body_timeout{30};

// WebSocket messages.
inline constexpr std::size_t ws_message_bytes = 4 * 1024;            // larger: close 1009
inline constexpr std::size_t ws_outbound_messages = 256;             // a client that stops reading is closed
inline constexpr std::size_t ws_outbound_bytes = 1024 * 1024;
// Per participant (every connection of theirs shares one bucket, so a
// reconnect does not refill it).
inline constexpr double ws_messages_per_second = protocol::inputs_per_second; // sustained client rate
inline constexpr double ws_message_burst = protocol::input_burst;             // above it: close 1008
// New connections of one participant: the page waits 250 ms or more
// before it reconnects (web/js/training/connection.js), so a sustained rate
// above 4/s is not the page. A short burst covers a reload. Above it: close 1013.
inline constexpr double ws_attaches_per_second = 4.0;
inline constexpr double ws_attach_burst = 3.0;

// Connections. The cap on open connections follows the open-file limit
// (net/open_files.hpp): what is left after reserving descriptors for the
// database, static files and logs.
inline constexpr std::size_t reserved_descriptors_min = 64;
inline constexpr std::size_t reserved_descriptors_divisor = 8;        // reserve soft_limit / 8 when larger
inline constexpr std::size_t min_connections = 16;
// One client address (not a trusted proxy) may hold this many at once:
// a browser opens about six, a household or a small lab behind one NAT a few
// dozen. --connections-per-address changes it.
inline constexpr std::size_t connections_per_address = 64;
// After accept() fails (out of descriptors, above all) the listener waits
// this long before it tries again, instead of failing in a tight loop, and
// closes up to accept_evict_batch idle connections to free descriptors.
inline constexpr std::chrono::milliseconds accept_backoff{50};
inline constexpr std::size_t accept_evict_batch = 16;

} // namespace clicker::net::limits
