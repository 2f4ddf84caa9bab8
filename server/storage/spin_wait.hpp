#pragma once
// Waiting for a hand-off between two busy threads that is usually
// microseconds away (clicker simulate's scheduler and writer): spinning
// briefly first saves the two thread wake-ups a condition variable costs,
// which on a paravirtualised machine were most of a simulation's wall time.

#include <chrono>
#include <thread>

namespace clicker::storage {

inline void cpu_relax()
{
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause(); // no system call, unlike yield
#else
    std::this_thread::yield();
#endif
}

// Spins until ready() or for at most `limit`; returns ready(). The caller
// then sleeps on its condition variable as usual if it must.
template <class Ready> bool spin_until(Ready ready, std::chrono::microseconds limit)
{
    const auto give_up = std::chrono::steady_clock::now() + limit;
    while (!ready()) {
        if (std::chrono::steady_clock::now() >= give_up) {
            return false;
        }
        cpu_relax();
    }
    return true;
}

} // namespace clicker::storage
