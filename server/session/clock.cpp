#include "server/session/clock.hpp"

#include "server/clock/wall_clock.hpp"

namespace clicker::session {

ClockSource steady_clock_source()
{
    return ClockSource{
        [] { return std::chrono::steady_clock::now(); },
        clock::wall_now_us,
    };
}

} // namespace clicker::session
