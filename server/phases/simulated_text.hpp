#pragma once
// Free text a simulated participant types (clicker simulate): marked as
// simulated, a few words, within the field's length.

#include "learner/core/types.hpp"

#include <cstddef>
#include <string>

namespace clicker::phases {

[[nodiscard]] std::string simulated_text(std::size_t max_length, learner::Rng& rng);
// A uniform pick of 0..n-1 (n >= 1).
[[nodiscard]] std::size_t simulated_pick(std::size_t n, learner::Rng& rng);

} // namespace clicker::phases
