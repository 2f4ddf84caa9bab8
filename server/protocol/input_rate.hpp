#pragma once
// How fast a participant's page may send inputs: WebSocket messages during a
// training block (net/limits.hpp), practice moves and answers over HTTP
// (practice/). A person presses a few times a second at most; 20 a second
// sustained, with a burst of 40, leaves a fast trainer untouched and stops a
// script from filling the write queue.

namespace clicker::protocol {

inline constexpr double inputs_per_second = 20.0;
inline constexpr double input_burst = 40.0;

} // namespace clicker::protocol
