#include "server/flow/assignment.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

using clicker::flow::choose_cell;

namespace {

enum class Fate { complete, abandon, exclude };

struct Active {
    int cell;
    int ends_at;
    Fate fate;
};

// Arrivals one per tick; each participant stays active a random while, then
// completes, abandons (its slot is released) or is excluded/screened out
// (does not count). Dropped places are refilled by new arrivals, as a panel
// does, until everyone has finished; `arrivals` counts the planned ones.
std::vector<int> simulate(int cells, int arrivals, std::uint64_t seed)
{
    std::mt19937_64 rng(seed);
    std::vector<int> completed(static_cast<std::size_t>(cells), 0);
    std::vector<Active> active;
    int planned = arrivals;
    for (int tick = 0; planned > 0 || !active.empty(); ++tick) {
        // Finish whoever is due.
        for (auto it = active.begin(); it != active.end();) {
            if (it->ends_at > tick) {
                ++it;
                continue;
            }
            if (it->fate == Fate::complete) {
                ++completed[static_cast<std::size_t>(it->cell)];
            } else {
                ++planned; // the place is refilled
            }
            it = active.erase(it);
        }
        if (planned == 0) {
            continue;
        }
        --planned;
        std::vector<int> fill = completed;
        for (const auto& a : active) {
            ++fill[static_cast<std::size_t>(a.cell)];
        }
        const int cell = choose_cell(fill, true, rng());
        const double u = std::uniform_real_distribution<double>(0, 1)(rng);
        const Fate fate = u < 0.15 ? Fate::abandon : u < 0.25 ? Fate::exclude : Fate::complete;
        active.push_back({cell, tick + 1 + static_cast<int>(rng() % 40), fate});
    }
    return completed;
}

} // namespace

TEST(Assignment, BalancedPicksTheLeastFilledCell)
{
    EXPECT_EQ(choose_cell({3, 1, 2}, true, 7), 1);
    for (std::uint64_t s = 0; s < 50; ++s) {
        const int c = choose_cell({2, 1, 1, 3}, true, s);
        EXPECT_TRUE(c == 1 || c == 2);
    }
}

TEST(Assignment, TiesAreBrokenBySeedBothWays)
{
    std::set<int> seen;
    for (std::uint64_t s = 0; s < 100; ++s) {
        seen.insert(choose_cell({0, 0, 0, 0}, true, s));
        EXPECT_EQ(choose_cell({0, 0, 0, 0}, true, s), choose_cell({0, 0, 0, 0}, true, s));
    }
    EXPECT_EQ(seen.size(), 4u);
}

TEST(Assignment, RandomModeUsesEveryCell)
{
    std::vector<int> counts(4, 0);
    for (std::uint64_t s = 0; s < 4000; ++s) {
        ++counts[static_cast<std::size_t>(choose_cell({100, 0, 0, 0}, false, s))];
    }
    for (const int c : counts) {
        EXPECT_GT(c, 800);
    }
}

TEST(Assignment, TenThousandArrivalsWithDropOutsEndBalanced)
{
    for (const int cells : {2, 8, 24}) {
        for (std::uint64_t seed : {1ULL, 2ULL, 3ULL}) {
            const auto completed = simulate(cells, 10000, seed);
            const auto [lo, hi] = std::minmax_element(completed.begin(), completed.end());
            EXPECT_LE(*hi - *lo, 1) << cells << " cells, seed " << seed;
            int total = 0;
            for (const int c : completed) {
                total += c;
            }
            EXPECT_EQ(total, 10000) << "every planned place ends completed";
        }
    }
}
