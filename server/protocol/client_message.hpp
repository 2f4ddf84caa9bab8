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

// An action suggestion (Raza et al.'s action assignment): the action the
// participant wants the agent to take from the state on screen.
struct SuggestMessage {
    std::int64_t seq = 0;        // the same counter as feedback
    std::int64_t step = 0;       // the step index on screen at the press
    std::string action;          // a direction name; the session checks it against the domain
    InputDevice input = InputDevice::button;
    double client_time_ms = 0.0;
};

// The participant pressed "Finish training" (LAMBDAS' stop rule).
struct FinishMessage {
    std::int64_t seq = 0;
    std::int64_t step = 0;
    double client_time_ms = 0.0;
};

// The page drew step `step` in the animation frame at `frame_time_ms`
// (requestAnimationFrame's time); `drawn_ms` is performance.now() after drawing.
struct RenderedMessage {
    std::int64_t step = 0;
    double frame_time_ms = 0.0;
    double drawn_ms = 0.0;
};

// The answer to a ping: the page's performance.now() when it got it.
struct PongMessage {
    std::int64_t id = 0;
    double client_time_ms = 0.0;
};

// hidden: the tab; blur: the window; focus: focus left the training area;
// confirm: the page asks the participant to confirm "Finish training".
enum class PauseReason { hidden, blur, focus, confirm };

// The tab was hidden or lost focus; the block pauses until a resume.
struct PauseMessage {
    PauseReason reason = PauseReason::hidden;
    double client_time_ms = 0.0;
};

// The participant clicked "Click to continue".
struct ResumeMessage {
    double client_time_ms = 0.0;
};

struct ParseError {
    std::string reason;
};

using ClientMessage = std::variant<FeedbackMessage, SuggestMessage, FinishMessage, RenderedMessage, PongMessage, PauseMessage,
                                   ResumeMessage, ParseError>;

[[nodiscard]] ClientMessage parse_client_message(std::string_view text);

[[nodiscard]] std::string_view to_string(InputDevice d);
[[nodiscard]] std::string_view to_string(PauseReason r);

} // namespace clicker::protocol
