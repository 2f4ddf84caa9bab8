#include "server/session/clock.hpp"

namespace clicker::session {

ClockSource steady_clock_source()
{
    return ClockSource{
        [] { return std::chrono::steady_clock::now(); },
        [] {
            return std::chrono::duration_cast<std::chrono::microseconds>(
                       std::chrono::system_clock::now().time_since_epoch())
                .count();
        },
    };
}

} // namespace clicker::session
