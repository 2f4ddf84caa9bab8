#include "server/phases/simulated_text.hpp"

#include <array>
#include <random>

namespace clicker::phases {

std::size_t simulated_pick(std::size_t n, learner::Rng& rng)
{
    return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng);
}

std::string simulated_text(std::size_t max_length, learner::Rng& rng)
{
    static constexpr std::array<const char*, 12> words{"I",    "rewarded", "the",  "dog",   "when", "it",
                                                       "moved", "towards",  "room", "and",   "punished", "otherwise"};
    std::string out = "(simulated)";
    const std::size_t n = 3 + simulated_pick(20, rng);
    for (std::size_t i = 0; i < n; ++i) {
        const std::string w = words[simulated_pick(words.size(), rng)];
        if (out.size() + 1 + w.size() > max_length) {
            break;
        }
        out += " " + w;
    }
    return out.substr(0, max_length);
}

} // namespace clicker::phases
