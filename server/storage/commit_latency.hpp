#pragma once
// How long the writer's transactions take (BEGIN to COMMIT of one batch),
// for /metrics: the disk's share of every acknowledgement's delay. Not
// thread-safe: the writer updates it under its own mutex.

#include <array>
#include <cstdint>

namespace clicker::storage {

struct CommitLatency {
    // Upper bounds of the buckets in microseconds; the last bucket is open.
    static constexpr std::array<std::int64_t, 10> bounds_us{250,   500,   1000,  2500,   5000,
                                                            10000, 25000, 50000, 100000, 250000};

    std::array<std::uint64_t, bounds_us.size() + 1> counts{};
    std::uint64_t count = 0;
    std::int64_t sum_us = 0;

    void add(std::int64_t us);
};

} // namespace clicker::storage
