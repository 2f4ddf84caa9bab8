#include "server/net/open_files.hpp"

#include "server/net/limits.hpp"

#include <sys/resource.h>

#include <algorithm>

namespace clicker::net {

std::size_t connections_for(std::size_t open_files)
{
    const std::size_t reserve =
        std::max(limits::reserved_descriptors_min, open_files / limits::reserved_descriptors_divisor);
    return open_files > reserve + limits::min_connections ? open_files - reserve : limits::min_connections;
}

DescriptorBudget raise_open_file_limit()
{
    DescriptorBudget budget;
    rlimit limit{};
    if (::getrlimit(RLIMIT_NOFILE, &limit) != 0) {
        budget.open_files = budget.soft_before = 1024;
        budget.max_connections = connections_for(budget.open_files);
        return budget;
    }
    budget.soft_before = static_cast<std::size_t>(limit.rlim_cur);
    // An unlimited hard limit still stops at the kernel's nr_open (2^20 by default).
    const rlim_t target = limit.rlim_max == RLIM_INFINITY ? rlim_t{1} << 20 : limit.rlim_max;
    if (limit.rlim_cur != RLIM_INFINITY && limit.rlim_cur < target) {
        rlimit raised = limit;
        raised.rlim_cur = target;
        if (::setrlimit(RLIMIT_NOFILE, &raised) == 0) {
            limit = raised;
        }
    }
    budget.open_files = limit.rlim_cur == RLIM_INFINITY ? std::size_t{1} << 20 : static_cast<std::size_t>(limit.rlim_cur);
    budget.max_connections = connections_for(budget.open_files);
    return budget;
}

} // namespace clicker::net
