#include "server/flow/assignment.hpp"

#include "server/study/seeds.hpp"

#include <algorithm>

namespace clicker::flow {

int choose_cell(const std::vector<int>& fill, bool balanced, std::uint64_t seed)
{
    if (fill.empty()) {
        return 0;
    }
    const std::uint64_t draw = study::derive_seed(seed, "assignment");
    if (!balanced) {
        return static_cast<int>(draw % fill.size());
    }
    const int least = *std::min_element(fill.begin(), fill.end());
    std::vector<int> ties;
    for (int i = 0; i < static_cast<int>(fill.size()); ++i) {
        if (fill[static_cast<std::size_t>(i)] == least) {
            ties.push_back(i);
        }
    }
    return ties[static_cast<std::size_t>(draw % ties.size())];
}

} // namespace clicker::flow
