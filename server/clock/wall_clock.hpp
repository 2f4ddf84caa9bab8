#pragma once
// The system's wall clock in microseconds since the Unix epoch: the default
// clock of everything that stamps rows (the flow, practice, language models,
// sign-ins). Each takes its clock injected, so clicker simulate can give it
// virtual time instead; this is what clicker serve gives.

#include <cstdint>

namespace clicker::clock {

[[nodiscard]] std::int64_t wall_now_us();

} // namespace clicker::clock
