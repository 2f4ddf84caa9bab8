#include "server/storage/commit_latency.hpp"

#include <algorithm>

namespace clicker::storage {

void CommitLatency::add(std::int64_t us)
{
    us = std::max<std::int64_t>(us, 0);
    const auto it = std::lower_bound(bounds_us.begin(), bounds_us.end(), us);
    ++counts[static_cast<std::size_t>(it - bounds_us.begin())];
    ++count;
    sum_us += us;
}

} // namespace clicker::storage
