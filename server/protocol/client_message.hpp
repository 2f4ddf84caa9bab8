#pragma once
// Messages from the page, parsed from untrusted text without exceptions
// escaping. Anything malformed becomes a ParseError with a sentence for the
// client; docs/PROTOCOL.md is the reference.

#include <cstdint>
#include <string>
#include <string_view>
#include <variant>

namespace clicker::protocol {

inline constexpr int version = 1;

enum class InputDevice { button, key };

// A reward (+1) or punish (-1) press for the step the participant saw.
struct FeedbackMessage {
    std::int64_t seq = 0;        // the page's sequence number, for dedup and ack
    std::int64_t step = 0;       // the step index on screen at the press
    int value = 0;               // +1 or -1
    InputDevice input = InputDevice::button;
    double client_time_ms = 0.0; // performance.now() at the press
};

struct ParseError {
    std::string reason;
};

using ClientMessage = std::variant<FeedbackMessage, ParseError>;

[[nodiscard]] ClientMessage parse_client_message(std::string_view text);

[[nodiscard]] std::string_view to_string(InputDevice d);

} // namespace clicker::protocol
