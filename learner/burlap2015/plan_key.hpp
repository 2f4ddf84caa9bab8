#pragma once
// The state key of the 2015 planner (BURLAP's DiscreteMaskHashingFactory as
// the study configured it): agent x/y and every block's x/y. The block's
// colour and shape were part of the key too, but they never change within a
// layout, so positions alone identify the key. The facing direction is NOT
// part of it: two states that differ only in direction share cache entries
// and search nodes.

#include "learner/cleanup/layout.hpp"

#include <cstddef>
#include <functional>
#include <vector>

namespace clicker::learner::burlap2015 {

struct PlanKey {
    std::vector<int> coords; // agent x, agent y, block0 x, block0 y, ...

    friend bool operator==(const PlanKey&, const PlanKey&) = default;
};

[[nodiscard]] inline PlanKey plan_key(const cleanup::Positions& p)
{
    PlanKey k;
    k.coords.reserve(2 + 2 * p.block_x.size());
    k.coords.push_back(p.agent_x);
    k.coords.push_back(p.agent_y);
    for (std::size_t b = 0; b < p.block_x.size(); ++b) {
        k.coords.push_back(p.block_x[b]);
        k.coords.push_back(p.block_y[b]);
    }
    return k;
}

struct PlanKeyHash {
    [[nodiscard]] std::size_t operator()(const PlanKey& k) const noexcept
    {
        std::size_t h = 1469598103934665603ULL;
        for (int c : k.coords) {
            h ^= static_cast<std::size_t>(c) + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
        }
        return h;
    }
};

} // namespace clicker::learner::burlap2015
